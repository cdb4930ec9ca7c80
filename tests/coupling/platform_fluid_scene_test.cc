// End to end at coarse resolution (Δx = 16 mm, 2-D slice, 1 period after the ramp): the main
// scene runs as a user runs it, writes the output contract, the peak fluid/solid stress ratio
// exceeds 1 (the sloshing adds to the rigid-cargo inertia, validation.md §1) and the fluid peak
// lies near a maximum of |tank acceleration|: x = A sin(2π(t − t₀)/T) has |ẍ| largest at the
// phases 0.25 and 0.75 of the period.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../app/run_seiche.h"

#include <cmath>
#include <regex>

TEST(PlatformFluidScene, CoarseRunRatioAboveOneAndPeakNearMaximumAcceleration)
{
  namespace st   = seiche::testing;
  const auto dir = st::fresh_directory("platform_fluid_coarse");
  std::string prm = st::read_text(st::source_dir() / "prm" / "platform_fluid.prm");
  ASSERT_FALSE(prm.empty());
  const auto set = [&](const std::string &from, const std::string &to) {
    const auto pos = prm.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    prm.replace(pos, from.size(), to);
  };
  prm = std::regex_replace(prm, std::regex("set Particle spacing +=[^\n]*"),
                           "set Particle spacing = 0.016");
  set("set Periods      = 5", "set Periods      = 1");
  set("set Particle output interval = 0.05", "set Particle output interval = 0");
  set("set Rig VTU interval         = 0.05", "set Rig VTU interval         = 0");
  // Rigid cells (influence factors) and no band companions keep the test short: the
  // superelement's cells are the scene's default but need the 5-minute reduction first.
  prm = std::regex_replace(prm, std::regex("set Model +=[^\n]*"), "set Model = rigid");
  prm = std::regex_replace(prm, std::regex("set Band spacing ratio +=[^\n]*"), "set Band spacing ratio = 0");
  prm = std::regex_replace(prm, std::regex("set Band time step ratio +=[^\n]*"),
                           "set Band time step ratio = 0");
  prm = std::regex_replace(prm, std::regex("set Band time step spacing +=[^\n]*"),
                           "set Band time step spacing = run");
  st::write_text(dir / "coarse.prm", prm);
  const auto run = st::run_seiche((dir / "coarse.prm").string() + " --output " + (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const auto out = dir / "out";
  const std::string header = st::read_text(out / "loadcells.csv").substr(0, 300);
  EXPECT_EQ(header.rfind("time_s,F1_N,F2_N,F3_N,F4_N,F1x_N,F1y_N,F1z_N,M1x_Nm,M1y_Nm,M1z_Nm,F2x_N", 0), 0u)
    << header;
  for (const char *f : {"hotspots.csv", "probes.csv", "tank_force.csv", "solid/loadcells.csv",
                        "solid/hotspots.csv", "report.md"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;

  const auto j = nlohmann::json::parse(st::read_text(out / "summary.json"));
  for (const char *key :
       {"peak_von_mises_fluid_Pa", "peak_von_mises_solid_Pa", "fluid_to_solid_ratio",
        "peak_time_over_T", "utilization", "utilization_ultimate", "required_safety_factor",
        "verdict", "fatigue_damage_per_hour", "endurance_ratio", "coupling_lag_s", "breadth_m",
        "wall_time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["breadth_m"].get<double>(), 0.07);
  EXPECT_DOUBLE_EQ(j["coupling_lag_s"].get<double>(), 1e-3);
  const double ratio = j["fluid_to_solid_ratio"];
  const double phase = j["peak_phase"];
  std::cout << "fluid/solid " << ratio << ", peak t/T " << j["peak_time_over_T"] << " (phase "
            << phase << ")" << std::endl;
  EXPECT_GT(ratio, 1.0);
  EXPECT_LT(std::min(std::abs(phase - 0.25), std::abs(phase - 0.75)), 0.1);
}

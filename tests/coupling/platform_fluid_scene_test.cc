// End to end at coarse resolution (Δx = 16 mm, 2-D slice, 1 period after the ramp): the main
// scene runs as a user runs it, writes the output contract, the peak fluid/solid stress ratio
// exceeds 1 (the sloshing adds to the rigid-cargo inertia, doc/validation.md §1) and the fluid peak
// lies near a maximum of |tank acceleration|: x = A sin(2π(t − t₀)/T) has |ẍ| largest at the
// phases 0.25 and 0.75 of the period.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_seiche.h"

#include <seiche/io/csv_writer.h>

#include <cmath>
#include <iomanip>
#include <regex>
#include <sstream>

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
  // superelement's cells are the scene's default but need the reduction (50 s) first.
  prm = std::regex_replace(prm, std::regex("set Model +=[^\n]*"), "set Model = rigid");
  prm = std::regex_replace(prm, std::regex("set Band spacing ratio +=[^\n]*"), "set Band spacing ratio = 0");
  prm = std::regex_replace(prm, std::regex("set Band time step ratio +=[^\n]*"),
                           "set Band time step ratio = 0");
  prm = std::regex_replace(prm, std::regex("set Band time step spacing +=[^\n]*"),
                           "set Band time step spacing = run");
  prm = std::regex_replace(prm, std::regex("set Band round-off runs +=[^\n]*"),
                           "set Band round-off runs = 0");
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

// The uncertainty band next to the verdict: its companions are the scene itself at
// 1.5 Δx, at 2 Δt_mbd (window scaled alike) and on a cell grid shifted by Δx/3, so each
// companion's peak must be that of an independent run of the scene at those settings; the band
// is the sum of the three relative changes, and the verdict judges the band's upper edge: with
// a required safety factor between the plain one, yield/σ_peak, and the band's,
// yield/(σ_peak (1 + band)), the verdict is "fail". The cells' peak axial and side forces get
// their bands from the same runs, and the ratings judge their upper edges.
// All runs share one explicit fluid domain: the automatic one grows with the companion's wall
// thickness, which shifts the cell grid, and the impact peak of this chaotic flow moves by
// several per cent under such round-off-level changes (benchmarks/coupling/README.md).
TEST(PlatformFluidScene, UncertaintyBandFromIndependentRunsJudgesItsUpperEdge)
{
  namespace st   = seiche::testing;
  const auto dir = st::fresh_directory("platform_fluid_band");
  const std::string base = st::with_settings(
    st::read_text(st::source_dir() / "prm" / "platform_fluid.prm"),
    {{"Particle spacing", "0.016"}, {"Periods", "1"}, {"Particle output interval", "0"},
     {"Rig VTU interval", "0"}, {"Model", "rigid"}, {"Solid filler comparison", "false"},
     {"Fluid domain", "-0.75, -0.25, -0.2, 0.75, 0.25, 0.75"}});
  ASSERT_FALSE(base.empty());
  const auto run = [&](const std::string &name,
                       const std::vector<std::pair<std::string, std::string>> &settings) {
    st::write_text(dir / (name + ".prm"), st::with_settings(base, settings));
    const auto r = st::run_seiche((dir / (name + ".prm")).string() + " --output " +
                                  (dir / name).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return nlohmann::json::parse(st::read_text(dir / name / "summary.json"));
  };
  const std::vector<std::pair<std::string, std::string>> no_band = {
    {"Band spacing ratio", "0"}, {"Band time step ratio", "0"}, {"Band round-off runs", "0"}};
  auto with = [&](std::vector<std::pair<std::string, std::string>> s) {
    s.insert(s.end(), no_band.begin(), no_band.end());
    return s;
  };
  const nlohmann::json plain_run = run("plain", no_band);
  const nlohmann::json coarse_run = run("coarse", with({{"Particle spacing", "0.024"}}));
  const nlohmann::json long_run   = run("long_step", with({{"Multibody time step", "2e-3"},
                                                          {"Exchange interval", "2e-3"},
                                                          {"Probe interval", "2e-3"}}));
  const double peak   = plain_run["peak_von_mises_fluid_Pa"];
  const double coarse = coarse_run["peak_von_mises_fluid_Pa"];
  const double longer = long_run["peak_von_mises_fluid_Pa"];
  // The round-off companion's domain: the lower corner moved by Δx/(1 + 2), as the scene does.
  std::ostringstream shifted;
  shifted << std::setprecision(17);
  for (const double v : {-0.75, -0.25, -0.2})
    shifted << v - 0.016 / 3 << ", ";
  shifted << "0.75, 0.25, 0.75";
  const nlohmann::json shifted_run = run("shifted", with({{"Fluid domain", shifted.str()}}));
  const double         regridded   = shifted_run["peak_von_mises_fluid_Pa"];
  const auto force_band = [&](const std::string &key) {
    const double f = plain_run[key];
    return std::abs(coarse_run[key].get<double>() - f) / f +
           std::abs(long_run[key].get<double>() - f) / f +
           std::abs(shifted_run[key].get<double>() - f) / f;
  };
  const double band_spacing  = std::abs(coarse - peak) / peak;
  const double band_step     = std::abs(longer - peak) / peak;
  const double band_round_off = std::abs(regridded - peak) / peak;
  const double band          = band_spacing + band_step + band_round_off;
  ASSERT_GT(band, 1e-4) << "the companions must differ for the verdict check below";
  const double safety      = 215e6 / peak;
  const double safety_band = safety / (1 + band);
  const double required    = std::sqrt(safety * safety_band);

  const auto j = run("band", {{"Band spacing ratio", "1.5"}, {"Band time step ratio", "2"},
                              {"Band time step spacing", "run"}, {"Band round-off runs", "1"},
                              {"Required safety factor", std::to_string(required)}});
  // The 2-D run is deterministic at a given thread count: the same settings give the same peak.
  const double tol = 1e-9;
  EXPECT_NEAR(j["peak_von_mises_fluid_Pa"].get<double>() / peak, 1., tol);
  ASSERT_EQ(j["band_runs"].size(), 4u) << j["band_runs"];
  const auto &spacing_run = j["band_runs"][1];
  const auto &step_run    = j["band_runs"][2];
  EXPECT_DOUBLE_EQ(spacing_run["particle_spacing_m"].get<double>(), 0.024);
  EXPECT_DOUBLE_EQ(spacing_run["multibody_time_step_s"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(step_run["particle_spacing_m"].get<double>(), 0.016);
  EXPECT_DOUBLE_EQ(step_run["multibody_time_step_s"].get<double>(), 2e-3);
  EXPECT_NEAR(spacing_run["peak_von_mises_Pa"].get<double>() / coarse, 1., tol);
  EXPECT_NEAR(step_run["peak_von_mises_Pa"].get<double>() / longer, 1., tol);
  EXPECT_NEAR(j["band_runs"][3]["peak_von_mises_Pa"].get<double>() / regridded, 1., tol);
  EXPECT_NEAR(j["band_change_spacing"].get<double>(), band_spacing, 1e-6 * band);
  EXPECT_NEAR(j["band_change_time_step"].get<double>(), band_step, 1e-6 * band);
  EXPECT_NEAR(j["band_change_round_off"].get<double>(), band_round_off, 1e-6 * band);
  EXPECT_NEAR(j["uncertainty_band"].get<double>(), band, 1e-6 * band);
  EXPECT_NEAR(j["safety_factor_with_band"].get<double>() / safety_band, 1., 1e-6);
  EXPECT_GT(j["safety_factor"].get<double>(), j["required_safety_factor"].get<double>());
  EXPECT_LT(j["safety_factor_with_band"].get<double>(), j["required_safety_factor"].get<double>());
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["verdict_checks"]["stress"], false);
  for (const std::string force : {"axial", "side"})
    {
      const std::string key  = "peak_" + force + "_force_N";
      const double      band_f = force_band(key);
      EXPECT_GT(band_f, 1e-4) << force;
      EXPECT_NEAR(j["band_" + force + "_force"].get<double>(), band_f, 1e-6 * band_f) << force;
      EXPECT_NEAR(j["peak_" + force + "_force_judged_N"].get<double>() /
                    (plain_run[key].get<double>() * (1 + band_f)),
                  1., 1e-6)
        << force;
    }
  std::cout << "peak " << peak << " Pa; band " << band << " (Δx " << band_spacing << ", Δt_mbd "
            << band_step << ", round-off " << band_round_off << "); safety " << safety << " → "
            << safety_band << std::endl;

  // `Band time step spacing = companion` (the 3-D scene's choice, the cheaper pair): the Δt_mbd
  // companion runs at the Δx companion's spacing and its change, of the stress and of each
  // cell force, is taken against the Δx companion, not against this run.
  const nlohmann::json coarse_long_run =
    run("coarse_long_step", with({{"Particle spacing", "0.024"}, {"Multibody time step", "2e-3"},
                                  {"Exchange interval", "2e-3"}, {"Probe interval", "2e-3"}}));
  const auto pair_change = [&](const std::string &key) {
    const double f = plain_run[key], c = coarse_run[key], cl = coarse_long_run[key];
    return std::abs(c - f) / f + std::abs(cl - c) / c;
  };
  const auto k = run("band_at_companion", {{"Band spacing ratio", "1.5"},
                                           {"Band time step ratio", "2"},
                                           {"Band time step spacing", "companion"},
                                           {"Band round-off runs", "0"}});
  ASSERT_EQ(k["band_runs"].size(), 3u) << k["band_runs"];
  const auto &companion_step_run = k["band_runs"][2];
  EXPECT_DOUBLE_EQ(companion_step_run["particle_spacing_m"].get<double>(), 0.024);
  EXPECT_DOUBLE_EQ(companion_step_run["multibody_time_step_s"].get<double>(), 2e-3);
  const double coarse_longer = coarse_long_run["peak_von_mises_fluid_Pa"];
  EXPECT_NEAR(companion_step_run["peak_von_mises_Pa"].get<double>() / coarse_longer, 1., tol);
  const double step_at_companion = std::abs(coarse_longer - coarse) / coarse;
  EXPECT_GT(std::abs(step_at_companion - band_step), 1e-4)
    << "the two references must differ for the check to tell them apart";
  EXPECT_NEAR(k["band_change_time_step"].get<double>(), step_at_companion, 1e-6 * band);
  EXPECT_NEAR(k["uncertainty_band"].get<double>(), band_spacing + step_at_companion, 1e-6 * band);
  for (const std::string force : {"axial", "side"})
    {
      const std::string key    = "peak_" + force + "_force_N";
      const double      band_f = pair_change(key);
      EXPECT_NEAR(k["band_" + force + "_force"].get<double>(), band_f, 1e-6 * band_f) << force;
    }
}

// The platform's motion as sines with a phase and without the ramp, or as a table, and the
// user's pressure probes and wave gauges in the coupled scene (README.md, Motion tables and
// Probes). A cosine start, x = A sin(2π(t − t₀)/T + π/2) with no ramp, holds the platform at
// x = A until t₀; the table's knots are met exactly by its interpolation. At t = 0 the water
// is at rest, so a probe near the bottom reads the hydrostatic ρ g (d − z) and a gauge the
// fill depth d = 0.75 · 0.535 m. Motions a 2-D slice cannot follow, tables that end early,
// probes outside the tank and repeated names are refused before any work.
TEST(PlatformFluidScene, HarmonicWithPhaseTableAndUserProbes)
{
  namespace st   = seiche::testing;
  const auto dir = st::fresh_directory("platform_fluid_motions");
  const double A = 0.02, T = 1.12, t0 = 0.2, d = 0.75 * 0.535, rho = 1000., g = 9.80665;
  const std::string base = st::with_settings(
    st::read_text(st::source_dir() / "prm" / "platform_fluid.prm"),
    {{"Particle spacing", "0.016"}, {"Periods", "1"}, {"Rest time", std::to_string(t0)},
     {"Ramp periods", "0"}, {"Particle output interval", "0"}, {"Rig VTU interval", "0"},
     {"Model", "rigid"}, {"Solid filler comparison", "false"}, {"Band spacing ratio", "0"},
     {"Band time step ratio", "0"}, {"Band round-off runs", "0"},
     {"Inset", "1.5\n  set Pressure probes = bottom: 0.2, 0, 0.03\n"
               "  set Wave gauges = middle: 0; right: 0.3"}});
  const auto run = [&](const std::string &name, const std::string &motion,
                       const std::vector<std::pair<std::string, std::string>> &more = {}) {
    auto settings = more;
    settings.insert(settings.begin(), {"Amplitude", "0.087\n" + motion});
    st::write_text(dir / (name + ".prm"), st::with_settings(base, settings));
    return st::run_seiche((dir / (name + ".prm")).string() + " --output " + (dir / name).string());
  };

  const auto cosine = run("cosine", "  set Type = harmonic\n  set Harmonic terms = x: " +
                                      std::to_string(A) + ", " + std::to_string(T) +
                                      ", 1.5707963267948966");
  ASSERT_EQ(cosine.exit_code, 0) << cosine.output;
  const auto out = dir / "cosine";
  const auto probes = seiche::io::read_csv(out / "probes.csv");
  EXPECT_EQ(probes.columns, (std::vector<std::string>{"time_s", "P1_Pa", "P2_Pa", "bottom_Pa"}));
  EXPECT_NEAR(probes.rows.front()[probes.column("bottom_Pa")], rho * g * (d - 0.03),
              0.1 * rho * g * (d - 0.03));
  const auto eta = seiche::io::read_csv(out / "elevation.csv");
  ASSERT_EQ(eta.columns, (std::vector<std::string>{"time_s", "middle_m", "right_m"}));
  EXPECT_NEAR(eta.rows.front()[eta.column("middle_m")], d, 0.02);
  EXPECT_NEAR(eta.rows.front()[eta.column("right_m")], d, 0.02);
  const auto platform = seiche::io::read_csv(out / "platform.csv");
  EXPECT_NEAR(platform.rows.front()[platform.column("x_m")], A, 1e-6);
  const auto j = nlohmann::json::parse(st::read_text(out / "summary.json"));
  EXPECT_EQ(j["motion_type"], "harmonic");
  ASSERT_EQ(j["pressure_probes"].size(), 1u);
  EXPECT_GE(j["pressure_probes"][0]["peak_Pa"].get<double>(), rho * g * (d - 0.03) * 0.9);
  EXPECT_EQ(j["wave_gauges"][1]["name"], "right");

  // A table of x = A sin(2π(t − t₀)/T) after t₀, sampled every 10 ms to beyond the end.
  const auto table = dir / "sway.txt";
  {
    std::ostringstream rows;
    rows << std::setprecision(17) << "# time x y z roll pitch yaw\n";
    for (int k = 0; k <= 150; ++k)
      {
        const double t = 0.01 * k;
        rows << t << ' ' << (t > t0 ? A * std::sin(2 * M_PI * (t - t0) / T) : 0.) << " 0 0 0 0 0\n";
      }
    st::write_text(table, rows.str());
  }
  const auto tabulated = run("table", "  set Type = table\n  set Table file = " + table.string());
  ASSERT_EQ(tabulated.exit_code, 0) << tabulated.output;
  const auto moved = seiche::io::read_csv(dir / "table" / "platform.csv");
  const double t_crest = t0 + 0.25 * T; // a knot: 0.48 s
  bool         found   = false;
  for (const auto &row : moved.rows)
    if (std::abs(row[moved.column("time_s")] - t_crest) < 1e-9)
      {
        EXPECT_NEAR(row[moved.column("x_m")], A, 1e-6);
        found = true;
      }
  EXPECT_TRUE(found);
  EXPECT_EQ(nlohmann::json::parse(st::read_text(dir / "table" / "summary.json"))["motion_type"], "table");

  const std::pair<std::string, std::string> bad[] = {
    {"  set Type = harmonic\n  set Harmonic terms = y: 0.01, 1.12, 0", "Motion/Harmonic terms"},
    {"  set Type = harmonic\n  set Harmonic terms = x: 0.01, 0, 0", "Motion/Harmonic terms"},
    {"  set Type = table\n  set Table file = " + (dir / "missing.txt").string(), "Motion/Table file"},
  };
  for (const auto &[motion, entry] : bad)
    {
      const auto r = run("bad", motion);
      EXPECT_NE(r.exit_code, 0) << motion;
      EXPECT_NE(r.output.find(entry), std::string::npos) << r.output;
      EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "summary.json")) << motion;
    }
  {
    std::ostringstream rows;
    for (int k = 0; k <= 100; ++k)
      rows << 0.01 * k << " 0 0 0 0 0 0\n";
    st::write_text(dir / "short.txt", rows.str());
  }
  const auto short_table = run("bad", "  set Type = table\n  set Table file = " + (dir / "short.txt").string());
  EXPECT_NE(short_table.exit_code, 0);
  EXPECT_NE(short_table.output.find("a table reaching the run's end"), std::string::npos)
    << short_table.output;
  for (const auto &[probes, entry] :
       std::vector<std::pair<std::string, std::string>>{
         {"out: 0.6, 0, 0.1", "Probes/Pressure probes"},
         {"P1: 0.2, 0, 0.1", "Probes/Pressure probes"}})
    {
      const auto r = run("bad", "", {{"Pressure probes", probes}});
      EXPECT_NE(r.exit_code, 0) << probes;
      EXPECT_NE(r.output.find(entry), std::string::npos) << r.output;
    }
}

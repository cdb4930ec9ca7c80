// Craig–Bampton load cells inside the solid-filler rig, end to end as a user runs them: the
// load-cell reduction scene builds a coarse superelement, the platform scene carries the rig on
// it. Checked against references outside the superelement path:
//  - the four cells carry the supported weight at rest (masses from the dimensions,
//    doc/validation.md §1, §6);
//  - the hot-spot von Mises stress per newton of axial force at rest equals that of a direct
//    FE static solve of the same mesh under the rated axial load (the load-cell static scene).
//    Tolerance 3 %: the rig's cells also carry their own weight (a few newtons against 243 N of
//    axial force) and small bushing moments, and the superelement samples its hot spots
//    at cell points while the static scene takes vertex maxima.
// And the scene gets its superelement itself: named with its reduction .prm, the file is reused
// when its input hash matches that .prm's inputs, and built into the run's output folder
// (saying so) when they differ.
#include "reference_rig.h"
#include "run_seiche.h"

#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/io/summary_json.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seiche::testing;

namespace
{
  // A coarse cell, the same for the superelement and the direct FE solve.
  const std::vector<std::pair<std::string, std::string>> coarse_cell = {
    {"Mesh file", (source_dir() / "meshes" / "s_beam_loadcell.geo").string()},
    {"Mesh size", "0.005"},
    {"Write VTU", "false"}};
} // namespace

TEST(PlatformSuperelement, StaticWeightAndStressAgainstDirectFESolve)
{
  const auto dir = fresh_directory("platform_superelement");

  auto reduction = with_settings(read_text(source_dir() / "prm" / "loadcell_reduction.prm"),
                                 coarse_cell);
  reduction = with_settings(reduction, {{"Number of modes", "6"},
                                        {"Full-model references", "false"},
                                        {"Reference frequencies", "0"}});
  write_text(dir / "reduction.prm", reduction);
  auto run = run_seiche((dir / "reduction.prm").string() + " --output " + (dir / "se").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  auto fe_static = with_settings(read_text(source_dir() / "prm" / "loadcell_static.prm"),
                                 coarse_cell);
  fe_static = with_settings(fe_static, {{"Mesh size factors", "1"}, {"Refinement", "uniform"}});
  write_text(dir / "static.prm", fe_static);
  run = run_seiche((dir / "static.prm").string() + " --output " + (dir / "static").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto   rated          = seiche::io::read_json(dir / "static" / "summary.json")["load_cases"][0];
  const double stress_per_newton = rated["max_von_mises_Pa"].get<double>() / 1961.33;

  const auto rig = with_settings(read_text(source_dir() / "prm" / "platform_solid.prm"),
                                 {{"Rest time", "0.2"},
                                  {"Periods", "1"},
                                  {"VTU interval", "0.5"},
                                  {"Model", "superelement"},
                                  {"Superelement file", (dir / "se" / "superelement.h5").string()},
                                  {"Reduction parameter file", ""}});
  write_text(dir / "rig.prm", rig);
  run = run_seiche((dir / "rig.prm").string() + " --output " + (dir / "rig").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const auto   cells = seiche::io::read_csv(dir / "rig" / "loadcells.csv");
  const double m = supported_mass_from_dimensions(), g = seiche::physical_constants::gravity;
  double       sum = 0;
  for (const char *name : {"F1_N", "F2_N", "F3_N", "F4_N"})
    sum += cells.rows.front()[cells.column(name)];
  EXPECT_NEAR(sum, -m * g, 1e-3 * m * g);

  const auto hotspots = seiche::io::read_csv(dir / "rig" / "hotspots.csv");
  ASSERT_FALSE(hotspots.rows.empty());
  for (unsigned i = 1; i <= 4; ++i)
    {
      const double force  = cells.rows.front()[cells.column("F" + std::to_string(i) + "_N")];
      const double stress = hotspots.rows.front()[hotspots.column("vm" + std::to_string(i) + "_Pa")];
      EXPECT_NEAR(stress / std::abs(force), stress_per_newton, 0.03 * stress_per_newton)
        << "cell F" << i << ": " << stress << " Pa under " << force << " N";
    }

  const auto summary = seiche::io::read_json(dir / "rig" / "summary.json");
  ASSERT_FALSE(summary["peak_von_mises_Pa"].is_null());
  EXPECT_GT(summary["peak_von_mises_Pa"].get<double>(),
            hotspots.rows.front()[hotspots.column("vm1_Pa")]);

  // The same file named with the reduction .prm it came from: reused, nothing built.
  const auto with_reduction = [&](const std::filesystem::path &reduction_prm) {
    return with_settings(rig, {{"Reduction parameter file", reduction_prm.string()}});
  };
  write_text(dir / "rig_reuse.prm", with_reduction(dir / "reduction.prm"));
  run = run_seiche((dir / "rig_reuse.prm").string() + " --output " + (dir / "reuse").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("building it"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "reuse" / "superelement"));
  const auto reused = seiche::io::read_json(dir / "reuse" / "summary.json");
  EXPECT_EQ(reused["superelement_source"].get<std::string>().rfind("reused", 0), 0u);
  EXPECT_EQ(reused["peak_von_mises_Pa"].get<double>(), summary["peak_von_mises_Pa"].get<double>());

  // Other inputs (the interfaces' coupling changed): the stale file is left alone and a
  // superelement is built into the run's folder.
  write_text(dir / "reduction_averaging.prm",
             with_settings(reduction, {{"Coupling", "averaging"}}));
  write_text(dir / "rig_build.prm", with_reduction(dir / "reduction_averaging.prm"));
  run = run_seiche((dir / "rig_build.prm").string() + " --output " + (dir / "build").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("building it"), std::string::npos) << run.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "build" / "superelement" / "superelement.h5"));
  const auto built = seiche::io::read_json(dir / "build" / "summary.json");
  EXPECT_EQ(built["superelement_source"].get<std::string>().rfind("built", 0), 0u);
}

// The load-cell static scene end to end, on a coarse mesh series: equilibrium of reactions and
// applied load, the hot spot at a slot root (where the S-beam's bending path turns), and the
// peak's change under refinement.
#include "run_seiche.h"

#include <seiche/io/summary_json.h>

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using namespace seiche::testing;

namespace
{
  // Geometry of the test cell, passed explicitly so the expected slot roots follow from it.
  constexpr double W = 0.0508, H = 0.0762, s = 0.004, d = 0.024, wall = 0.019, r = 0.0015;

  std::string test_prm(const std::filesystem::path &dir, const std::string &refinement = "uniform")
  {
    std::string prm = read_text(source_dir() / "prm" / "loadcell_static.prm");
    prm = std::regex_replace(prm, std::regex("set Mesh file *=.*"),
                             "set Mesh file = " + (source_dir() / "meshes" / "s_beam_loadcell.geo").string());
    prm = std::regex_replace(prm, std::regex("set Geometry parameters *=.*"),
                             "set Geometry parameters = slot_height = 0.004, beam_depth = 0.024, "
                             "wall_width = 0.019, fillet_radius = 0.0015");
    prm = std::regex_replace(prm, std::regex("set Mesh size *=.*"), "set Mesh size = 0.004");
    prm = std::regex_replace(prm, std::regex("set Mesh size factors *=.*"), "set Mesh size factors = 1, 0.75");
    prm = std::regex_replace(prm, std::regex("set Refinement *=.*"), "set Refinement = " + refinement);
    prm = std::regex_replace(prm, std::regex("set Write VTU *=.*"), "set Write VTU = true");
    write_text(dir / "cell.prm", prm);
    return (dir / "cell.prm").string();
  }
} // namespace

TEST(LoadCellStatic, EquilibriumHotSpotAndConvergence)
{
  const auto dir = fresh_directory("load_cell_static");
  const auto run = run_seiche(test_prm(dir) + " --output " + (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const auto summary = seiche::io::read_json(dir / "out" / "summary.json");
  for (const char *key : {"max_von_mises_Pa", "max_von_mises_location_m", "yield_strength_Pa",
                          "utilization", "utilization_ultimate", "safety_factor",
                          "required_safety_factor", "verdict", "n_dofs", "wall_time_s"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "loadcases.pvd"));
  EXPECT_NEAR(summary["utilization"].get<double>(),
              summary["max_von_mises_Pa"].get<double>() / 215e6, 1e-12);

  const auto &rated = summary["load_cases"][0];
  // Reactions of the clamped bottom hole balance the 1961.33 N pulled at the top hole.
  const auto reaction = rated["surface_wrenches"]["bottom_load"]["force_N"];
  EXPECT_NEAR(reaction[2].get<double>(), -1961.33, 1961.33 * 1e-6);
  EXPECT_NEAR(reaction[0].get<double>(), 0, 1961.33 * 1e-6);
  EXPECT_NEAR(reaction[1].get<double>(), 0, 1961.33 * 1e-6);

  // The axial load's hot spot sits at a slot root: the rounded end of the upper slot
  // (x = W/2 − wall, z = H − end block − s/2) or of the lower slot (x = −W/2 + wall).
  const double end_block = (H - 2 * s - d) / 2;
  const auto   at        = rated["max_von_mises_location_m"];
  const double x = at[0], z = at[2];
  const double to_upper = std::hypot(x - (W / 2 - wall), z - (H - end_block - s / 2));
  const double to_lower = std::hypot(x - (-W / 2 + wall), z - (end_block + s / 2));
  EXPECT_LT(std::min(to_upper, to_lower), s / 2 + r) << "peak at x = " << x << ", z = " << z;

  // Refinement from 4 mm to 3 mm bulk size changes the peak by less than 5 %.
  const auto &series = rated["mesh_convergence"];
  ASSERT_EQ(series.size(), 2u);
  const double coarse = series[0]["max_von_mises_Pa"], fine = series[1]["max_von_mises_Pa"];
  EXPECT_LT(std::abs(fine - coarse) / fine, 0.05) << coarse << " -> " << fine;

  // Linear elasticity: the 150 % overload case scales the rated stress by 1.5 exactly.
  EXPECT_NEAR(summary["load_cases"][1]["max_von_mises_Pa"].get<double>() / rated["max_von_mises_Pa"].get<double>(),
              1.5, 1e-6);
}

// The stress-focused series (fe/stress_error_indicator.h, fe/mesh_size_field.h) end to end on a
// coarse cell: from 8 mm, each next mesh refined where the stress error indicator is largest,
// at most 2 remeshings. The meshes shrink at the hot spot (the slot roots) while the bulk keeps
// its size, and summary.json reports every step.
TEST(LoadCellStatic, StressFocusedSeriesRefinesAtTheHotSpot)
{
  const auto dir = fresh_directory("load_cell_static_focused");
  std::string prm = test_prm(dir, "stress focused");
  prm = std::regex_replace(read_text(prm), std::regex("set Initial size factor *=.*"), "set Initial size factor = 2");
  prm = std::regex_replace(prm, std::regex("set Write VTU *=.*"), "set Write VTU = false");
  prm = std::regex_replace(prm, std::regex("set Peak tolerance *=.*"),
                           "set Peak tolerance = 0.01\n  set Maximum refinement steps = 2");
  write_text(dir / "focused.prm", prm);
  const auto run = run_seiche((dir / "focused.prm").string() + " --output " + (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const auto summary = seiche::io::read_json(dir / "out" / "summary.json");
  EXPECT_EQ(summary["mesh_refinement"], "stress focused");
  const auto &series = summary["mesh_series"];
  ASSERT_GE(series.size(), 2u);
  ASSERT_LE(series.size(), 3u);
  for (const auto &step : series)
    for (const char *key : {"n_dofs", "wall_time_s", "max_von_mises_Pa", "max_von_mises_nodal_average_Pa",
                            "smallest_cell_size_m", "largest_cell_size_m"})
      EXPECT_TRUE(step.contains(key)) << key;
  // Finer at the hot spot than the first mesh, and no cell much larger than its bulk size.
  EXPECT_LT(series.back()["smallest_cell_size_m"].get<double>(),
            0.75 * series[0]["smallest_cell_size_m"].get<double>());
  EXPECT_LT(series.back()["largest_cell_size_m"].get<double>(), 2 * 0.008);
  // The verdict's figures are those of the last step; its band the change from the one before.
  EXPECT_EQ(summary["n_dofs"], series.back()["n_dofs"]);
  EXPECT_DOUBLE_EQ(summary["max_von_mises_Pa"].get<double>(), series.back()["max_von_mises_Pa"].get<double>());
  const double last = series.back()["max_von_mises_Pa"], before = series[series.size() - 2]["max_von_mises_Pa"];
  EXPECT_NEAR(summary["convergence_band"].get<double>(), std::abs(last - before) / last, 1e-12);
  EXPECT_EQ(summary["mesh_series_converged"].get<bool>(), std::abs(last - before) / last < 0.01);

  // The hot spot stays at a slot root (as on the uniform meshes).
  const double end_block = (H - 2 * s - d) / 2;
  const auto   at        = summary["load_cases"][0]["max_von_mises_location_m"];
  const double x = at[0], z = at[2];
  const double to_upper = std::hypot(x - (W / 2 - wall), z - (H - end_block - s / 2));
  const double to_lower = std::hypot(x - (-W / 2 + wall), z - (end_block + s / 2));
  EXPECT_LT(std::min(to_upper, to_lower), s / 2 + r) << "peak at x = " << x << ", z = " << z;
}

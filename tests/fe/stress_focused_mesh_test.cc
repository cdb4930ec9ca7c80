// The stress-focused mesh series (fe/stress_error_indicator.h, fe/mesh_size_field.h, the
// background size field of fe/gmsh_mesh.h) on Kirsch's quarter plate with a hole
// (tests/fe/kirsch_solution.h, doc/validation.md §4): exact tractions on the outer edges make
// Kirsch's field the exact solution, so the peak von Mises stress is known, 3 S at the top of
// the hole (plane stress: σ_xx = 3 S, σ_yy = σ_xy = 0 there), and the peak of a mesh can be
// checked against it rather than against a finer mesh.
//
// The series must (1) put small elements at the hole and large ones far from it, and (2)
// reach the analytic peak within the tolerance with fewer DoFs than the uniform series of the
// same .geo halving the size each step. The tolerance is 0.1 %: degree 2 puts the coarsest
// meshes' peaks within 1 % already (0.4–0.8 %, not monotone), so a looser one would not tell
// the series apart. The hole is faceted by gmsh's first-order mesh, which costs less than the
// tolerance at the sizes reached.
#include "kirsch_solution.h"
#include "test_directory.h"

#include <seiche/fe/elasticity_problem.h>
#include <seiche/fe/gmsh_mesh.h>
#include <seiche/fe/mesh_size_field.h>
#include <seiche/fe/stress_error_indicator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>

namespace
{
  using namespace seiche::fe;
  constexpr double a = 0.4, R = 1.0, S = 100e6; // hole radius, half width (m), remote σ (Pa)
  constexpr double tolerance = 0.001;            // on the peak against 3 S

  /// One mesh of the plate and its solution.
  struct Solved
  {
    dealii::Triangulation<2>              triangulation;
    std::unique_ptr<ElasticityProblem<2>> problem;
    StaticSolution                        solution;

    double peak_error() const { return std::abs(solution.peak_body.von_mises - 3 * S) / (3 * S); }
  };

  std::unique_ptr<Solved> solve_plate(const std::filesystem::path &dir, const std::string &name,
                                      const double mesh_size, const MeshSizeField *field)
  {
    const char *source = std::getenv("SEICHE_SOURCE_DIR");
    EXPECT_NE(source, nullptr) << "SEICHE_SOURCE_DIR is not set (CTest sets it)";
    const std::filesystem::path geo = std::filesystem::path(source ? source : ".") /
                                      "tests/fe/kirsch_quarter_plate.geo";
    auto s = std::make_unique<Solved>();
    const PhysicalGroups groups =
      read_mesh<2>(geo, {{"mesh_size", mesh_size}, {"hole_radius", a}, {"half_width", R}}, dir,
                   name + ".msh", s->triangulation, field);
    ElasticityProblem<2>::Settings settings;
    settings.degree       = 2;
    settings.plane_stress = true;
    s->problem = std::make_unique<ElasticityProblem<2>>(s->triangulation, groups,
                                                        IsotropicElasticMaterial(), settings);
    s->problem->setup_system({Support{"x0", {{true, false, false}}}, Support{"y0", {{false, true, false}}}},
                             {});
    s->problem->assemble_system();
    LoadCase exact;
    exact.traction_functions = {
      {"right", [](const Vector3 &x) {
         const auto k = seiche::testing::kirsch_stress(x[0], x[1], a, S);
         return Vector3{{k[0], k[2], 0}};
       }},
      {"top", [](const Vector3 &x) {
         const auto k = seiche::testing::kirsch_stress(x[0], x[1], a, S);
         return Vector3{{k[2], k[1], 0}};
       }}};
    s->solution = s->problem->solve(exact);
    std::cout << "  " << name << ": " << s->triangulation.n_active_cells() << " cells, "
              << s->problem->get_dof_handler().n_dofs() << " DoFs, peak "
              << s->solution.peak_body.von_mises / S << " S at (" << s->solution.peak_body.location[0]
              << ", " << s->solution.peak_body.location[1] << "), error " << 100 * s->peak_error()
              << " %" << std::endl;
    return s;
  }

  /// Mean cell size (mean edge length) of the cells whose centre lies within `radius` of `p`.
  double mean_size_near(const dealii::Triangulation<2> &triangulation, const dealii::Point<2> &p,
                        const double radius)
  {
    const std::vector<double> h = cell_sizes(triangulation);
    double                    sum = 0;
    unsigned                  n = 0, c = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (cell->center().distance(p) < radius)
          sum += h[c], ++n;
        ++c;
      }
    EXPECT_GT(n, 0u);
    return n > 0 ? sum / n : 0.0;
  }
} // namespace

TEST(FeStressFocusedMesh, RefinesAtTheHoleAndReachesKirschsPeakWithFewerDoFs)
{
  const auto dir = seiche::testing::fresh_directory("plate");

  // Uniform series: the size halves until the peak is within the tolerance of 3 S.
  dealii::types::global_dof_index uniform_dofs = 0;
  for (double h = 0.2; h > 0.004 && uniform_dofs == 0; h /= 2)
    {
      const auto s = solve_plate(dir, "uniform_" + std::to_string(h), h, nullptr);
      if (s->peak_error() < tolerance)
        uniform_dofs = s->problem->get_dof_handler().n_dofs();
    }
  ASSERT_GT(uniform_dofs, 0u) << "the uniform series never reached the analytic peak";

  // Stress-focused series from the coarsest uniform mesh: the indicator's target falls by
  // 0.5^p per step (the hot spot's size halves, as in the uniform series).
  const double h0 = 0.2;
  std::unique_ptr<Solved>      s = solve_plate(dir, "focused_0", h0, nullptr);
  std::optional<MeshSizeField> field;
  double                       initial = 0;
  for (unsigned step = 1; step <= 8 && s->peak_error() >= tolerance; ++step)
    {
      const StressErrorIndicator indicator =
        stress_error_indicator(*s->problem, s->solution.displacement, s->solution.peak_body.von_mises);
      const double largest = *std::max_element(indicator.values.begin(), indicator.values.end());
      if (step == 1)
        initial = largest;
      SizeFieldSettings settings;
      settings.degree   = 2;
      settings.target   = initial * std::pow(0.5, 2.0 * step);
      settings.min_size = h0 / 200;
      settings.max_size = h0;
      field             = stress_focused_size_field(s->triangulation, indicator, settings);
      s                 = solve_plate(dir, "focused_" + std::to_string(step), h0, &*field);
    }
  const auto focused_dofs = s->problem->get_dof_handler().n_dofs();
  EXPECT_LT(s->peak_error(), tolerance);
  EXPECT_LT(focused_dofs, uniform_dofs / 2) << "stress focused " << focused_dofs << " DoFs, uniform "
                                        << uniform_dofs;

  // Small elements at the hole's hot spot, large ones in the far corner.
  const double at_hole = mean_size_near(s->triangulation, dealii::Point<2>(0, a), 0.05);
  const double far     = mean_size_near(s->triangulation, dealii::Point<2>(R, R), 0.25);
  std::cout << "  cell size at the hot spot " << at_hole << " m, in the far corner " << far << " m"
            << std::endl;
  EXPECT_LT(at_hole, 0.25 * far);

  // The peak sits at the hole's top, where Kirsch's 3 S is.
  EXPECT_LT(std::hypot(s->solution.peak_body.location[0], s->solution.peak_body.location[1] - a), 0.02);
}

TEST(FeStressFocusedMesh, BadInputIsRefused)
{
  dealii::Triangulation<2> triangulation;
  StressErrorIndicator     indicator; // no values for the cells
  const auto               dir = seiche::testing::fresh_directory("bad");
  const char *source = std::getenv("SEICHE_SOURCE_DIR");
  ASSERT_NE(source, nullptr);
  read_mesh<2>(std::filesystem::path(source) / "tests/fe/kirsch_quarter_plate.geo", {{"mesh_size", 0.2}},
               dir, "plate.msh", triangulation);
  SizeFieldSettings settings;
  settings.target = 0.01;
  EXPECT_THROW(stress_focused_size_field(triangulation, indicator, settings), std::invalid_argument);
  indicator.values.assign(triangulation.n_active_cells(), 0.1);
  indicator.excluded.assign(triangulation.n_active_cells(), false);
  settings.target = 0;
  EXPECT_THROW(stress_focused_size_field(triangulation, indicator, settings), std::invalid_argument);

  // A size field needs a .geo to remesh, and one of the mesh's dimension.
  settings.target = 0.01;
  const MeshSizeField field = stress_focused_size_field(triangulation, indicator, settings);
  dealii::Triangulation<2> other;
  EXPECT_THROW(read_mesh<2>(dir / "plate.msh", {}, dir, "again.msh", other, &field), std::invalid_argument);
  dealii::Triangulation<3> solid;
  EXPECT_THROW(read_mesh<3>(std::filesystem::path(source) / "tests/fe/kirsch_quarter_plate.geo", {}, dir,
                            "solid.msh", solid, &field),
               std::invalid_argument);
}

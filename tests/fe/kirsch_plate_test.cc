// Kirsch's plate with a circular hole (Kirsch 1898; Timoshenko & Goodier §35): a plate under
// remote tension S along x with a hole of radius a carries, in plane stress,
//
//   σ_xx = S [1 − a²/r² (3/2 cos 2θ + cos 4θ) + 3/2 a⁴/r⁴ cos 4θ]
//   σ_yy = S [  − a²/r² (1/2 cos 2θ − cos 4θ) − 3/2 a⁴/r⁴ cos 4θ]
//   σ_xy = S [  − a²/r² (1/2 sin 2θ + sin 4θ) + 3/2 a⁴/r⁴ sin 4θ]
//
// (σ_θθ = 3S at θ = ±90°, doc/validation.md §4). Prescribing σ·n of this field on the outer edges
// of a finite quarter plate, with the hole free and symmetry supports on x = 0 and y = 0,
// makes it the exact solution of the finite problem, so the error of the FE stress can be
// measured everywhere. The energy norm of the error,
//
//   ‖e‖_E² = ∫ (σ_h − σ) : C⁻¹ (σ_h − σ) dA,
//
// must fall as O(h^p) for degree p (Ciarlet, The Finite Element Method for Elliptic
// Problems, ch. 3-4) provided the hole is represented as a curve: the mesh is
// plate_with_a_hole's with its PolarManifold on the hole and TransfiniteInterpolationManifold
// on the cells, and the ElasticityProblem maps with MappingQ(p). (A faceted hole would cap
// degree 2 near O(h^1.5), doc/validation.md §4.)
#include "kirsch_solution.h"

#include <seiche/fe/elasticity_problem.h>
#include <seiche/fe/von_mises.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold_lib.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace
{
  using namespace seiche::fe;
  constexpr double a = 0.4, R = 1.0, S = 100e6; // hole radius, half width (m), remote σ (Pa)

  /// Kirsch's stress (σ_xx, σ_yy, σ_xy) at (x, y) (tests/fe/kirsch_solution.h).
  std::array<double, 3> kirsch_stress(const double x, const double y)
  {
    return seiche::testing::kirsch_stress(x, y, a, S);
  }

  /// Quarter of plate_with_a_hole (no padding: the square [−R, R]² less the hole), with the
  /// manifolds reattached (removing cells rebuilds the triangulation from its vertices and
  /// drops manifold and boundary ids) and boundary ids by edge: 1 x = 0, 2 y = 0, 3 x = R,
  /// 4 y = R, 5 the hole.
  void make_quarter_plate(dealii::Triangulation<2> &quarter)
  {
    dealii::Triangulation<2> plate;
    dealii::GridGenerator::plate_with_a_hole(plate, a, R, 0, 0, 0, 0);
    std::set<dealii::Triangulation<2>::active_cell_iterator> outside;
    for (const auto &cell : plate.active_cell_iterators())
      if (cell->center()[0] < 0 || cell->center()[1] < 0)
        outside.insert(cell);
    dealii::GridGenerator::create_triangulation_with_removed_cells(plate, outside, quarter);

    const double tol = 1e-9 * R;
    quarter.set_all_manifold_ids(1);
    for (const auto &face : quarter.active_face_iterators())
      if (face->at_boundary())
        {
          const dealii::Point<2> c = face->center();
          if (std::abs(c[0]) < tol)
            face->set_boundary_id(1);
          else if (std::abs(c[1]) < tol)
            face->set_boundary_id(2);
          else if (std::abs(c[0] - R) < tol)
            face->set_boundary_id(3);
          else if (std::abs(c[1] - R) < tol)
            face->set_boundary_id(4);
          else
            {
              // The hole: both vertices on r = a (the centre of a straight face is not).
              EXPECT_NEAR(face->vertex(0).norm(), a, tol);
              EXPECT_NEAR(face->vertex(1).norm(), a, tol);
              face->set_boundary_id(5);
              face->set_manifold_id(0);
            }
        }
    quarter.set_manifold(0, dealii::PolarManifold<2>(dealii::Point<2>()));
    dealii::TransfiniteInterpolationManifold<2> tfi;
    tfi.initialize(quarter);
    quarter.set_manifold(1, tfi);
  }

  /// Relative energy-norm error ‖σ_h − σ‖_E / ‖σ‖_E of the FE solution after `refinements`
  /// global refinements of the quarter plate, degree `degree`.
  double relative_energy_error(const unsigned int degree, const unsigned int refinements)
  {
    dealii::Triangulation<2> triangulation;
    make_quarter_plate(triangulation);
    triangulation.refine_global(refinements);
    PhysicalGroups groups;
    groups.boundaries = {{"x0", 1}, {"y0", 2}, {"right", 3}, {"top", 4}, {"hole", 5}};

    const IsotropicElasticMaterial steel;
    ElasticityProblem<2>::Settings settings;
    settings.degree       = degree;
    settings.plane_stress = true;
    ElasticityProblem<2> problem(triangulation, groups, steel, settings);
    problem.setup_system({Support{"x0", {{true, false, false}}}, Support{"y0", {{false, true, false}}}},
                         {});
    problem.assemble_system();
    LoadCase exact_tractions;
    // t = σ n with n = (1, 0) on x = R and (0, 1) on y = R; the hole is free (σ n = 0 there).
    exact_tractions.traction_functions = {
      {"right", [](const Vector3 &x) {
         const auto s = kirsch_stress(x[0], x[1]);
         return Vector3{{s[0], s[2], 0}};
       }},
      {"top", [](const Vector3 &x) {
         const auto s = kirsch_stress(x[0], x[1]);
         return Vector3{{s[2], s[1], 0}};
       }}};
    const StaticSolution solution = problem.solve(exact_tractions);

    // Plane-stress compliance: ε_xx = (σ_xx − ν σ_yy)/E, ε_yy = (σ_yy − ν σ_xx)/E,
    // γ_xy = 2 (1 + ν) σ_xy / E; the energy density is σ_xx ε_xx + σ_yy ε_yy + σ_xy γ_xy.
    const double E = steel.youngs_modulus, nu = steel.poissons_ratio;
    auto energy = [&](const double sxx, const double syy, const double sxy) {
      return (sxx * (sxx - nu * syy) + syy * (syy - nu * sxx) + 2 * (1 + nu) * sxy * sxy) / E;
    };
    const dealii::QGauss<2> q(degree + 3);
    dealii::FEValues<2>     fv(problem.get_mapping(), problem.get_fe(), q,
                               dealii::update_gradients | dealii::update_quadrature_points |
                                 dealii::update_JxW_values);
    std::vector<dealii::SymmetricTensor<2, 2>> strain(q.size());
    double                                     error2 = 0, norm2 = 0;
    for (const auto &cell : problem.get_dof_handler().active_cell_iterators())
      {
        fv.reinit(cell);
        fv[dealii::FEValuesExtractors::Vector(0)].get_function_symmetric_gradients(
          solution.displacement, strain);
        for (const unsigned k : fv.quadrature_point_indices())
          {
            const auto s_h = cauchy_stress<2>(strain[k], steel.lambda(), steel.mu(), true);
            const auto &x  = fv.quadrature_point(k);
            const auto  s  = kirsch_stress(x[0], x[1]);
            error2 += energy(s_h[0] - s[0], s_h[1] - s[1], s_h[5] - s[2]) * fv.JxW(k);
            norm2 += energy(s[0], s[1], s[2]) * fv.JxW(k);
          }
      }
    std::cout << "  degree " << degree << ", " << refinements << " refinements, "
              << triangulation.n_active_cells() << " cells, " << problem.get_dof_handler().n_dofs()
              << " DoFs:";
    return std::sqrt(error2 / norm2);
  }

  /// Observed rates log2(e_k / e_{k+1}) over uniform refinements (h halves each time).
  std::vector<double> observed_rates(const unsigned int degree)
  {
    // From 3 refinements (128 cells) on the rates are asymptotic; SEICHE_FE_FINE=1 (the
    // `validation` test) adds a fourth refinement.
    const unsigned first = 3, last = std::getenv("SEICHE_FE_FINE") ? 7 : 6;
    std::vector<double> errors, rates;
    for (unsigned k = first; k <= last; ++k)
      {
        errors.push_back(relative_energy_error(degree, k));
        std::cout << " relative energy error " << errors.back();
        if (errors.size() > 1)
          {
            rates.push_back(std::log2(errors[errors.size() - 2] / errors.back()));
            std::cout << ", rate " << rates.back();
          }
        std::cout << "\n";
      }
    return rates;
  }
} // namespace

TEST(FeKirsch, HoleIsACurveAndTheExactFieldMatchesAtTheHole)
{
  // The exact field itself: σ_θθ = σ_xx = 3 S at θ = 90°, traction-free hole.
  const auto top = kirsch_stress(0, a);
  EXPECT_NEAR(top[0], 3 * S, 1e-9 * S);
  EXPECT_NEAR(top[1], 0, 1e-9 * S);
  const double c = std::cos(0.3), s = std::sin(0.3);
  const auto   h = kirsch_stress(a * c, a * s);
  EXPECT_NEAR(h[0] * c + h[2] * s, 0, 1e-9 * S);
  EXPECT_NEAR(h[2] * c + h[1] * s, 0, 1e-9 * S);

  // After refinement the new hole vertices lie on the circle (the manifold is attached).
  dealii::Triangulation<2> quarter;
  make_quarter_plate(quarter);
  quarter.refine_global(2);
  unsigned n_hole_vertices = 0;
  for (const auto &face : quarter.active_face_iterators())
    if (face->at_boundary() && face->boundary_id() == 5)
      for (const unsigned v : face->vertex_indices())
        {
          EXPECT_NEAR(face->vertex(v).norm(), a, 1e-12);
          ++n_hole_vertices;
        }
  EXPECT_GT(n_hole_vertices, 8u);
}

TEST(FeKirsch, EnergyErrorRateDegree1)
{
  // ±0.15: a faceted hole would cap degree 2 near 1.5, a wrong stress (or traction) would
  // stall the error at a constant and the rate at 0.
  const std::vector<double> rates = observed_rates(1);
  for (const double r : rates)
    EXPECT_NEAR(r, 1.0, 0.15);
}

TEST(FeKirsch, EnergyErrorRateDegree2)
{
  const std::vector<double> rates = observed_rates(2);
  for (const double r : rates)
    EXPECT_NEAR(r, 2.0, 0.15);
}

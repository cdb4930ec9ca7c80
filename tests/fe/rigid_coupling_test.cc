// The rigid coupling written as master–slave constraints (RBE2 kinematics on six master DoFs,
// one solve per load case) against the superposition of the surface's unit rigid motions
// (one solve per rigid mode): both are the exact solution of the same constrained problem,
// the minimiser of the potential energy over the fields whose coupled surface moves rigidly,
// so they must agree to the solvers' tolerance, here 1e-8 relative, by AMG-CG and by the
// CHOLMOD factorisation alike. The load mixes a force, a moment and a reference point off the
// surface's centroid, so that every rigid mode is loaded. 3-D: the S-beam load cell (coarse);
// 2-D: a plane-stress strip clamped at one end, its other end coupled.
#include <seiche/fe/elasticity_problem.h>

#include <deal.II/grid/grid_generator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace
{
  using namespace seiche::fe;

  struct Result
  {
    std::vector<double>   u;
    std::array<double, 6> motion;
    double                peak, reaction_z, reaction_x;
  };

  template <int dim>
  Result solve(const dealii::Triangulation<dim> &triangulation, const PhysicalGroups &groups,
               const LinearSolver solver, const RigidCouplingMethod coupling,
               const std::string &clamp, const std::string &coupled, const RemoteLoad &load)
  {
    typename ElasticityProblem<dim>::Settings settings;
    settings.degree             = 2;
    settings.plane_stress       = true;
    settings.solver             = solver;
    settings.rigid_coupling     = coupling;
    settings.relative_tolerance = 1e-13;
    ElasticityProblem<dim> problem(triangulation, groups, IsotropicElasticMaterial(), settings);
    problem.setup_system({Support{clamp}}, {coupled});
    problem.assemble_system();
    LoadCase lc;
    lc.remote_loads = {load};
    const StaticSolution s = problem.solve(lc);
    Result               r;
    for (unsigned i = 0; i < s.displacement.size(); ++i)
      r.u.push_back(s.displacement(i));
    r.motion     = s.coupling_motions.at(coupled);
    r.peak       = s.peak_body.von_mises;
    r.reaction_x = s.surface_wrenches.at(clamp).force[0];
    r.reaction_z = s.surface_wrenches.at(clamp).force[dim - 1];
    // The coupled surface receives exactly the applied force.
    for (unsigned d = 0; d < dim; ++d)
      EXPECT_NEAR(s.surface_wrenches.at(coupled).force[d], load.force[d],
                  1e-8 * std::hypot(load.force[0], load.force[1], load.force[2]));
    return r;
  }

  void expect_same(const Result &a, const Result &reference, const char *what)
  {
    double diff = 0, norm = 0;
    for (unsigned i = 0; i < a.u.size(); ++i)
      {
        diff = std::max(diff, std::abs(a.u[i] - reference.u[i]));
        norm = std::max(norm, std::abs(reference.u[i]));
      }
    EXPECT_LT(diff / norm, 1e-8) << what;
    double motion_norm = 0, motion_diff = 0;
    for (unsigned k = 0; k < 3; ++k)
      {
        motion_norm = std::max(motion_norm, std::abs(reference.motion[k]));
        motion_diff = std::max(motion_diff, std::abs(a.motion[k] - reference.motion[k]));
      }
    EXPECT_LT(motion_diff / motion_norm, 1e-8) << what;
    EXPECT_NEAR(a.peak, reference.peak, 1e-8 * reference.peak) << what;
    EXPECT_NEAR(a.reaction_z, reference.reaction_z, 1e-8 * std::abs(reference.reaction_z)) << what;
  }
} // namespace

TEST(FeRigidCoupling, MasterSlaveReproducesUnitMotions3d)
{
  const std::filesystem::path source = std::getenv("SEICHE_SOURCE_DIR");
  dealii::Triangulation<3>    triangulation;
  const PhysicalGroups        groups =
    read_mesh<3>(source / "meshes/s_beam_loadcell.geo",
                 {{"slot_height", 0.004}, {"beam_depth", 0.024}, {"wall_width", 0.019},
                  {"fillet_radius", 0.0015}, {"mesh_size", 0.006}},
                 std::filesystem::current_path(), "rigid_coupling_test.msh", triangulation);
  RemoteLoad load{"top_load", {{150, -80, 1961.33}}, {{1.5, -2.0, 0.8}}, Coupling::rigid,
                  Vector3{{0.003, -0.002, 0.07}}};
  const Result reference = solve(triangulation, groups, LinearSolver::amg_cg,
                                 RigidCouplingMethod::unit_motions, "bottom_load", "top_load", load);
  // The clamp balances the applied force.
  EXPECT_NEAR(reference.reaction_z, -1961.33, 1e-6 * 1961.33);
  expect_same(solve(triangulation, groups, LinearSolver::amg_cg, RigidCouplingMethod::master_slave,
                    "bottom_load", "top_load", load),
              reference, "master-slave, AMG-CG");
  expect_same(solve(triangulation, groups, LinearSolver::cholesky,
                    RigidCouplingMethod::master_slave, "bottom_load", "top_load", load),
              reference, "master-slave, Cholesky");
}

TEST(FeRigidCoupling, MasterSlaveReproducesUnitMotions2d)
{
  // A 0.1 × 0.02 m strip; subdivided_hyper_rectangle colourised: x = 0 is 0, x = L is 1.
  dealii::Triangulation<2> triangulation;
  dealii::GridGenerator::subdivided_hyper_rectangle(triangulation, {20, 4}, dealii::Point<2>(0, 0),
                                                    dealii::Point<2>(0.1, 0.02), true);
  PhysicalGroups groups;
  groups.boundaries = {{"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3}};
  RemoteLoad load{"right", {{500, -1000, 0}}, {{0, 0, 20}}, Coupling::rigid,
                  Vector3{{0.12, 0.015, 0}}};
  const Result reference = solve(triangulation, groups, LinearSolver::amg_cg,
                                 RigidCouplingMethod::unit_motions, "left", "right", load);
  EXPECT_NEAR(reference.reaction_x, -500, 1e-6 * 1000);
  expect_same(solve(triangulation, groups, LinearSolver::amg_cg, RigidCouplingMethod::master_slave,
                    "left", "right", load),
              reference, "master-slave, AMG-CG");
  expect_same(solve(triangulation, groups, LinearSolver::cholesky,
                    RigidCouplingMethod::master_slave, "left", "right", load),
              reference, "master-slave, Cholesky");
}

// Water at rest in a 2-D tank with DBC and with mDBC walls (English et al. 2022): the pressure
// a sensor on the bottom reads (the kernel interpolation of the fluid's pressure at the
// boundary interface) against the hydrostatic ρ0 g d, d the depth of the water's volume
// (doc/validation.md §2; the force balance makes it the bottom's pressure whatever the
// particles' arrangement), and the gap between the fluid and the wall: the height of the
// lowest fluid layer above the interface less the lattice's own Δx/2.
#include <seiche/base/physical_constants.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "tank_setup.h"

using namespace seiche::sph;

namespace
{
  constexpr double depth = 0.2, rho0 = 1000., g = seiche::physical_constants::gravity;
  constexpr double dx = 0.01, p_bottom = rho0 * g * depth;

  struct Settled
  {
    double gap           = 0; ///< lowest fluid layer above the interface, less Δx/2 (m)
    double bottom_probe  = 0; ///< mean pressure read at the bottom's interface point (Pa)
  };

  /// The water `depth` deep, released `drop` above the bottom (0: resting on it, hydrostatic
  /// from the start), averaged over [settle, end] in steps of 0.1 s. The tank is 0.3 m long
  /// and high (3-D: 0.1 m long and broad, for a short run).
  template <int dim>
  Settled still_water(const WallBoundary wall, const double drop, const double settle,
                      const double end)
  {
    using Point = Eigen::Matrix<double, dim, 1>;
    // Only the walls differ between the runs: h and α of the DBC set for both.
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing = dx;
    prm.speed_of_sound   = 10. * std::sqrt(g * depth);
    prm.wall_boundary    = wall;
    RectangularTank tank;
    tank.length          = dim == 2 ? 0.3 : 0.1;
    tank.breadth         = 0.1;
    tank.height          = 0.3;
    const auto particles = generate_tank_particles<dim>(tank, prm, [&](const Point &p) {
      return p[dim - 1] > drop && p[dim - 1] < depth + drop;
    });
    WeaklyCompressibleSPH<dim> sph(prm);
    sph.add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
    DynamicBoundaryWall<dim> body("tank", particles.wall_positions, RigidBodyState());
    body.set_containment(particles.inner_box);
    body.set_ghost_nodes(particles.wall_ghost_nodes);
    sph.add_wall_body(std::move(body), particles.wall_densities, particles.particle_mass);
    sph.initialize(0.);

    Settled s;
    int     samples = 0;
    for (double t = settle; t <= end + 1e-9; t += 0.1, ++samples)
      {
        sph.advance_to(t);
        // The middle of the bottom, away from the walls.
        const double half_width = dim == 2 ? 0.05 : 0.02;
        const auto   central    = [&](const std::size_t i) {
          return sph.is_fluid(i) &&
                 (sph.position(i).template head<dim - 1>().array().abs() < half_width).all();
        };
        double lowest = 1e9;
        for (std::size_t i = 0; i < sph.n_particles(); ++i)
          if (central(i))
            lowest = std::min(lowest, sph.position(i)[dim - 1]);
        double      layer = 0;
        std::size_t n     = 0;
        for (std::size_t i = 0; i < sph.n_particles(); ++i)
          if (central(i) && sph.position(i)[dim - 1] < lowest + 0.5 * dx)
            {
              layer += sph.position(i)[dim - 1];
              ++n;
            }
        s.gap += layer / n - 0.5 * dx;
        s.bottom_probe += PressureProbe<dim>(Point::Zero()).measure(sph);
      }
    s.gap /= samples;
    s.bottom_probe /= samples;
    std::cout << dim << "-D " << (wall == WallBoundary::mdbc ? "mDBC" : "DBC") << ", drop " << drop
              << " m: gap " << s.gap << " m, bottom pressure " << s.bottom_probe << " Pa ("
              << 100. * (s.bottom_probe / p_bottom - 1.) << " % from rho0 g d)" << std::endl;
    return s;
  }
} // namespace

// Started hydrostatic on the bottom, DBC keeps the fluid where it is: no gap to close, and
// mDBC must read the bottom pressure at least as well.
TEST(ModifiedDynamicBoundary, HydrostaticStart)
{
  const Settled dbc  = still_water<2>(WallBoundary::dbc, 0., 1., 2.);
  const Settled mdbc = still_water<2>(WallBoundary::mdbc, 0., 1., 2.);
  EXPECT_LT(std::abs(mdbc.bottom_probe - p_bottom), 0.02 * p_bottom);
  EXPECT_LE(std::abs(mdbc.bottom_probe - p_bottom),
            std::abs(dbc.bottom_probe - p_bottom) + 0.002 * p_bottom);
  EXPECT_LT(std::abs(mdbc.gap), 0.1 * dx);
}

// Dropped 20 mm onto the bottom, the DBC wall particles keep the density the impact gave
// them and hold the water about h/2 off the wall; mDBC's follow the fluid and the gap closes.
// Both read the settled bottom pressure high: the water keeps some of the impact's
// compression (DBC +5.8 %, mDBC +6.9 %, the same whether sampled every 0.1 or 0.01 s;
// benchmarks/sph/README.md), so the pressure is bounded at 8 % for both.
TEST(ModifiedDynamicBoundary, SettledAfterDrop)
{
  const Settled dbc  = still_water<2>(WallBoundary::dbc, 0.02, 4., 6.);
  const Settled mdbc = still_water<2>(WallBoundary::mdbc, 0.02, 4., 6.);
  EXPECT_LT(mdbc.gap, 0.1 * dx);
  EXPECT_LT(mdbc.gap, 0.25 * dbc.gap);
  EXPECT_LT(std::abs(dbc.bottom_probe - p_bottom), 0.08 * p_bottom);
  EXPECT_LT(std::abs(mdbc.bottom_probe - p_bottom), 0.08 * p_bottom);
}

// The same in 3-D, shorter: the ghost nodes of faces, edges and corners.
TEST(ModifiedDynamicBoundary, HydrostaticStart3d)
{
  const Settled dbc  = still_water<3>(WallBoundary::dbc, 0., 0.3, 0.5);
  const Settled mdbc = still_water<3>(WallBoundary::mdbc, 0., 0.3, 0.5);
  EXPECT_LT(std::abs(mdbc.bottom_probe - p_bottom), 0.03 * p_bottom);
  EXPECT_LE(std::abs(mdbc.bottom_probe - p_bottom),
            std::abs(dbc.bottom_probe - p_bottom) + 0.002 * p_bottom);
  EXPECT_LT(std::abs(mdbc.gap), 0.1 * dx);
}

// Newton's third law between the fluid and the walls: over every interval the fluid's momentum
// changes by its weight's impulse less the impulse of the walls' wrench, M g Δt − ∫F dt, and
// its angular momentum about the tank's origin by the weight's moment less the walls' moment,
// ∫ M g x_c dt − ∫M dt (y axis; x_c the centroid, integrated by the trapezoidal rule). The pair
// forces are antisymmetric and central, so both hold to round-off and the integrator's
// error only if the wrench also carries the reaction of mDBC's penetration control, with its
// moment, which the impact of water dropped 0.1 m sets off. The column stands in the tank's
// rear two thirds, so that the moments do not cancel by symmetry. Measured over 0.01 s
// intervals to 0.25 s (after the impact, before the splash up the front wall): the largest
// momentum residual 1e-7 of M g Δt, the angular one 0.003 of M g (L/2) Δt; without the
// reaction 0.94 and 1.5.
TEST(ModifiedDynamicBoundary, FluidAndWallsExchangeMomentumThroughAnImpact)
{
  FluidParameters prm = FluidParameters::dbc_set(); // mDBC walls with the DBC set's h and α
  prm.particle_spacing = dx;
  prm.speed_of_sound   = 10. * std::sqrt(g * (depth + 0.1));
  prm.wall_boundary    = WallBoundary::mdbc;
  prm.breadth          = 0.1;
  RectangularTank tank;
  tank.length          = 0.3;
  tank.height          = 0.4;
  const auto simulation = test_support::make_tank_simulation<2>(
    prm, tank, [](const Eigen::Vector2d &p) { return p[0] < 0.05 && p[1] > 0.1 && p[1] < 0.1 + depth; });
  WeaklyCompressibleSPH<2> &sph = *simulation;
  sph.initialize(0.);

  const double mass = sph.total_fluid_mass() * prm.breadth;
  // Σ m v, Σ m (x × v)_y = Σ m (z u − x w) and the centroid's x, of the whole breadth.
  struct Totals
  {
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    double          angular = 0, centroid_x = 0;
  };
  const auto totals = [&]() {
    Totals r;
    for (std::size_t i = 0; i < sph.n_particles(); ++i)
      if (sph.is_fluid(i))
        {
          const double          m = sph.mass(i) * prm.breadth;
          const Eigen::Vector2d x = sph.position(i), v = sph.velocity(i);
          r.momentum += m * to_3d<2>(v);
          r.angular += m * (x[1] * v[0] - x[0] * v[1]);
          r.centroid_x += m * x[0] / mass;
        }
    return r;
  };
  Totals before      = totals();
  double worst_p     = 0, worst_l = 0;
  for (double t = 0.01; t <= 0.25 + 1e-9; t += 0.01)
    {
      sph.body(0).window().reset();
      sph.advance_to(t);
      const double          interval = sph.body(0).window().window_length();
      const Wrench          walls    = sph.body(0).window().average();
      const Totals          after    = totals();
      const Eigen::Vector3d residual =
        (after.momentum - before.momentum) - (mass * prm.gravity - walls.force) * interval;
      const double gravity_moment = mass * g * 0.5 * (before.centroid_x + after.centroid_x);
      const double angular_residual =
        (after.angular - before.angular) - (gravity_moment - walls.moment.y()) * interval;
      worst_p = std::max(worst_p, residual.norm() / (mass * g * interval));
      worst_l = std::max(worst_l, std::abs(angular_residual) / (mass * g * 0.5 * tank.length * interval));
      before  = after;
    }
  std::cout << "largest residual / (M g dt): momentum " << worst_p << "; angular momentum / (M g L/2 dt) "
            << worst_l << std::endl;
  EXPECT_EQ(sph.excluded_particles().count(), std::size_t{0});
  EXPECT_LT(worst_p, 1e-4);
  EXPECT_LT(worst_l, 0.01);
}

// mDBC needs a ghost node per wall particle.
TEST(ModifiedDynamicBoundary, WallWithoutGhostNodesRefused)
{
  FluidParameters prm;
  prm.wall_boundary = WallBoundary::mdbc;
  WeaklyCompressibleSPH<2> sph(prm);
  DynamicBoundaryWall<2>   wall("tank", {Eigen::Vector2d::Zero()}, RigidBodyState());
  EXPECT_THROW(sph.add_wall_body(wall, {rho0}, 1.), std::invalid_argument);
  EXPECT_THROW(wall.set_ghost_nodes({}), std::invalid_argument);
}

// The ghost nodes of a tank: a bottom particle mirrored across the bottom, a corner particle
// through the corner (the normal diagonal, English et al. 2022 Fig. 2).
TEST(ModifiedDynamicBoundary, TankGhostNodes)
{
  FluidParameters prm;
  prm.particle_spacing = 0.01;
  RectangularTank tank;
  tank.length          = 0.1;
  tank.height          = 0.1;
  const auto particles = generate_tank_particles<2>(tank, prm, 0.05);
  ASSERT_EQ(particles.wall_ghost_nodes.size(), particles.wall_positions.size());
  for (std::size_t k = 0; k < particles.wall_positions.size(); ++k)
    {
      const Eigen::Vector2d w = particles.wall_positions[k], gh = particles.wall_ghost_nodes[k];
      const Eigen::Vector2d mid = 0.5 * (w + gh);
      // The midpoint lies on the interface, the inner box's boundary.
      const bool on_x = std::abs(std::abs(mid[0]) - 0.05) < 1e-12;
      const bool on_z = std::abs(mid[1]) < 1e-12 || std::abs(mid[1] - 0.1) < 1e-12;
      EXPECT_TRUE(on_x || on_z) << w.transpose();
      EXPECT_TRUE(particles.inner_box.contains(gh)) << w.transpose();
      if (std::abs(w[0]) < 0.05 && w[1] < 0)
        {
          EXPECT_NEAR((gh - Eigen::Vector2d(w[0], -w[1])).norm(), 0., 1e-12);
        }
      if (w[0] < -0.05 && w[1] < 0)
        {
          EXPECT_NEAR((gh - Eigen::Vector2d(-0.1 - w[0], -w[1])).norm(), 0., 1e-12);
        }
    }
}

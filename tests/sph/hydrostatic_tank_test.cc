// Water at rest in a 2-D tank (doc/validation.md §2): p = ρ g (d − z) away from the walls, the free
// surface stays at its settled level (Fourtakas diffusion keeps hydrostatics), no particle
// crosses a wall, mass is conserved exactly, and the fluid's force on the tank is its weight
// (the fluid's momentum balance: Σ m a = wall force + M g ≈ 0).
#include <seiche/base/physical_constants.h>
#include <seiche/sph/probes.h>

#include <gtest/gtest.h>

#include "tank_setup.h"

using namespace seiche::sph;

namespace
{
  constexpr double depth = 0.2, rho0 = 1000., g = seiche::physical_constants::gravity;

  std::unique_ptr<WeaklyCompressibleSPH<2>> still_water(const double dx)
  {
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing = dx;
    prm.speed_of_sound   = 10. * std::sqrt(g * depth);
    prm.density_diffusion = DensityDiffusion::fourtakas;
    prm.breadth           = 0.07;
    RectangularTank tank;
    tank.length = 0.3;
    tank.height = 0.3;
    auto sph    = test_support::make_tank_simulation<2>(
      prm, tank, [](const Eigen::Vector2d &p) { return p[1] < depth; });
    sph->initialize(0.);
    return sph;
  }

  void run_still_water(const double settle_time, const double end_time)
  {
    const double dx  = 0.01;
    auto         sph = still_water(dx);
    const double mass0 = sph->total_fluid_mass();
    const std::size_t n0 = sph->n_fluid_particles();
    const ElevationProbe<2> surface(Eigen::Vector2d(0., 0.), 0.3);

    sph->advance_to(settle_time);
    const double settled = surface.measure(*sph);
    // The DBC gap lifts the surface by a fraction of Δx at most.
    EXPECT_NEAR(settled, depth, 1.5 * dx);

    double max_drift = 0, max_p_error = 0;
    sph->reset_wrench_average(0);
    for (double t = settle_time + 0.1; t <= end_time + 1e-9; t += 0.1)
      {
        sph->advance_to(t);
        max_drift = std::max(max_drift, std::abs(surface.measure(*sph) - settled));
        for (const double z : {0.05, 0.1, 0.15})
          {
            const double p = PressureProbe<2>(Eigen::Vector2d(0., z)).measure(*sph);
            max_p_error = std::max(max_p_error, std::abs(p - rho0 * g * (settled - z)));
          }
      }
    EXPECT_LT(max_drift, 0.2 * dx);
    EXPECT_LT(max_p_error, 0.03 * rho0 * g * depth);

    // Mass: same particles, same masses.
    EXPECT_EQ(sph->n_fluid_particles(), n0);
    EXPECT_EQ(sph->total_fluid_mass(), mass0);
    // No particle crossed a wall: every fluid particle is inside the inner box.
    for (std::size_t i = 0; i < sph->n_particles(); ++i)
      if (sph->is_fluid(i))
        {
          const auto x = sph->position(i);
          ASSERT_TRUE(std::abs(x[0]) < 0.15 && x[1] > 0 && x[1] < 0.3) << x.transpose();
        }
    // Weight on the tank (eq. 15 average over the window): whole slice, mass × breadth.
    const Wrench w      = sph->averaged_wrench(0);
    const double weight = mass0 * 0.07 * g;
    EXPECT_NEAR(w.force[2], -weight, 0.01 * weight);
    EXPECT_NEAR(w.force[0], 0., 0.01 * weight);
    // Moment about the tank origin (centre of the bottom) vanishes by symmetry.
    EXPECT_NEAR(w.moment[1], 0., 0.01 * weight * 0.15);
    EXPECT_LT(sph->fluid_momentum().norm(), 1e-3 * mass0 * std::sqrt(g * depth));
  }
} // namespace

TEST(HydrostaticTank, TwentySecondsAtRest) { run_still_water(1.0, 20.0); }

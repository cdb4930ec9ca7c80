// Stability stress test: the reference tank (doc/validation.md §1, 75 % fill) under the prescribed
// resonant sway A = 0.087 m, T = 1.12 s (C² ramp over the first period after 1 s at rest) for 100
// periods at a coarse Δx. Checked: the run reaches its end (no guard stops it: no NaN, no dt
// collapse, excluded particles below the limit); the fluid mass in the run plus the excluded mass
// is the initial mass (exclusions accounted for); no fluid particle penetrates a wall: the guard
// excludes none for it, and none is found beyond a wall at any sample (checked independently of the
// guard, in the tank frame); the fluid speed stays bounded by an energy argument. The 100 periods
// run the DBC set (FluidParameters::dbc_set(), the platform scenes' walls). The same checks hold
// the library's defaults (mDBC walls, h/Δx = 1.70, no artificial viscosity) through the 5
// resonant periods of the main case at Δx = 10 mm: their roof impacts are where the fluid used
// to pass the walls (benchmarks/sph/README.md).
// SEICHE_STRESS_PERIODS=n runs n periods instead of 100 (a quick look; the test as registered runs
// 100).
#include <seiche/base/physical_constants.h>
#include <seiche/sph/prescribed_sway.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "tank_setup.h"

using namespace seiche::sph;

namespace
{
  constexpr double L = 0.874, H = 0.535, d = 0.75 * 0.535, B = 0.07, g = seiche::physical_constants::gravity;
  constexpr double A = 0.087, T = 1.12, t0 = 1.;

  FluidParameters reference_fluid(const double dx, FluidParameters prm)
  {
    prm.particle_spacing      = dx;
    prm.speed_of_sound        = 10. * std::sqrt(g * d);
    prm.breadth               = B;
    prm.max_excluded_fraction = 0.01;
    return prm;
  }

  void run_resonant_sway(const FluidParameters &prm, const int periods)
  {
    RectangularTank tank;
    tank.length = L;
    tank.height = H;
    const PrescribedSway sway(A, T, t0, T);
    auto sph = test_support::make_tank_simulation<2>(
      prm, tank, [](const Eigen::Vector2d &p) { return p[1] < d; }, RigidBodyState(), 0.3);
    sph->body(0).set_prescribed_motion([sway](const double t) { return sway.state(t); });
    sph->initialize(0.);
    const double mass0 = sph->total_fluid_mass();

    // Energy bound on the fluid speed: a particle falling the tank height in the tank frame,
    // plus the tank's peak speed A ω, doubled for the jets resonance throws against the roof.
    const double v_bound = 2. * (std::sqrt(2. * g * H) + A * 2. * pi / T);
    const double tol     = prm.penetration_tolerance * prm.particle_spacing;
    double       v_max = 0, worst_outside = -1e30;
    const double t_end = t0 + periods * T;
    for (double t = 0.05; t <= t_end + 1e-9; t += 0.05)
      {
        ASSERT_NO_THROW(sph->advance_to(t)) << "at t = " << sph->time() << " s";
        const RigidBodyState s = sph->body(0).state_at(sph->time());
        for (std::size_t i = 0; i < sph->n_particles(); ++i)
          if (sph->is_fluid(i))
            {
              const Eigen::Vector2d y = DynamicBoundaryWall<2>::body_point(s, sph->position(i));
              worst_outside =
                std::max({worst_outside, std::abs(y[0]) - 0.5 * L, -y[1], y[1] - H});
              v_max = std::max(v_max, sph->velocity(i).norm());
            }
      }
    const ExcludedParticles &ex = sph->excluded_particles();
    std::cout << "resonant sway, " << periods << " periods at dx = " << prm.particle_spacing
              << " m: " << sph->n_steps() << " steps, max fluid speed " << v_max
              << " m/s (bound " << v_bound << "), deepest position beyond a wall face "
              << worst_outside << " m (tolerance " << tol << "), excluded " << ex.count() << " ("
              << ex.density << " density, " << ex.penetration << " wall, " << ex.domain
              << " domain), "
              << 100. * ex.mass / mass0 << " % of the mass\n";
    EXPECT_NEAR(sph->time(), t_end, 1e-9);
    EXPECT_NEAR(sph->total_fluid_mass() + ex.mass, mass0, 1e-6 * mass0);
    EXPECT_LE(ex.mass, prm.max_excluded_fraction * mass0);
    // No wall penetration: none excluded for it, and no particle left in the run beyond a face.
    EXPECT_EQ(ex.penetration, 0u);
    EXPECT_LT(worst_outside, tol);
    EXPECT_LT(v_max, v_bound);
  }
} // namespace

TEST(ResonantSwayStress, HundredPeriodsCoarse)
{
  const int periods = std::getenv("SEICHE_STRESS_PERIODS") ?
                        std::atoi(std::getenv("SEICHE_STRESS_PERIODS")) :
                        100;
  run_resonant_sway(reference_fluid(0.02, FluidParameters::dbc_set()), periods);
}

TEST(ResonantSwayStress, ModifiedWallsThroughTheImpacts)
{
  run_resonant_sway(reference_fluid(0.01, FluidParameters()), 5);
}

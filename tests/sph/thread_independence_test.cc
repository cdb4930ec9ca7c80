// A step's results do not depend on the thread count (WeaklyCompressibleSPH::step): the same
// dam break in a swaying, rolling tank on 1, 2 and 3 threads, and on the adaptive count, gives
// the same particles, bit for bit, with DBC and with mDBC walls and with particle shifting, and
// the same wrench to round-off (summed per chunk of particles in a fixed order, so in fact bit
// for bit too).
#include <seiche/base/physical_constants.h>

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "tank_setup.h"

using namespace seiche::sph;

namespace
{
  struct Outcome
  {
    std::vector<double> state; ///< every particle's position, velocity and density
    Wrench              wrench;
    double              time = 0;
  };

  Outcome run(const int threads, const bool adaptive, const WallBoundary wall = WallBoundary::dbc,
              const ParticleShifting shifting = ParticleShifting::none)
  {
    omp_set_num_threads(threads);
    const double    g = seiche::physical_constants::gravity;
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing = 0.004;
    prm.speed_of_sound   = 10. * std::sqrt(g * 0.2);
    prm.wall_boundary     = wall;
    prm.particle_shifting = shifting;
    RectangularTank tank;
    tank.length = 0.6;
    tank.height = 0.4;
    auto sph    = test_support::make_tank_simulation<2>(
      prm, tank, [](const Eigen::Vector2d &p) { return p[0] < 0. && p[1] < 0.2; });
    sph->set_adaptive_threads(adaptive);
    sph->initialize(0.);
    EXPECT_GE(sph->n_particles(), 4000u); // enough to run in parallel
    for (int k = 0; k < 40; ++k)
      {
        // Sway and roll, so that the walls move and the tank accelerates.
        RigidBodyState s;
        const double   t = sph->time();
        s.position       = Eigen::Vector3d(0.01 * std::sin(20. * t), 0., 0.);
        s.velocity       = Eigen::Vector3d(0.2 * std::cos(20. * t), 0., 0.);
        s.angular_velocity = Eigen::Vector3d(0., 0.3 * std::cos(20. * t), 0.);
        sph->set_body_state(0, s);
        sph->reset_wrench_average(0);
        sph->step();
      }
    Outcome o;
    o.time   = sph->time();
    o.wrench = sph->averaged_wrench(0);
    for (std::size_t i = 0; i < sph->n_particles(); ++i)
      {
        for (int d = 0; d < 2; ++d)
          {
            o.state.push_back(sph->position(i)[d]);
            o.state.push_back(sph->velocity(i)[d]);
          }
        o.state.push_back(sph->density(i));
      }
    return o;
  }
} // namespace

namespace
{
  void expect_thread_independent(const WallBoundary wall, const ParticleShifting shifting)
  {
    const int  saved     = omp_get_max_threads();
    const auto reference = run(1, false, wall, shifting);
    for (const auto &[threads, adaptive] : {std::pair{2, false}, {3, false}, {2, true}})
      {
        const auto other = run(threads, adaptive, wall, shifting);
        EXPECT_EQ(other.time, reference.time) << threads << " threads";
        ASSERT_EQ(other.state.size(), reference.state.size());
        std::size_t differing = 0;
        for (std::size_t k = 0; k < reference.state.size(); ++k)
          differing += other.state[k] != reference.state[k];
        EXPECT_EQ(differing, 0u) << threads << " threads";
        EXPECT_EQ(other.wrench.force, reference.wrench.force) << threads << " threads";
        EXPECT_EQ(other.wrench.moment, reference.wrench.moment) << threads << " threads";
      }
    omp_set_num_threads(saved);
  }
} // namespace

TEST(ThreadIndependence, SameResultsOnAnyThreadCount)
{
  expect_thread_independent(WallBoundary::dbc, ParticleShifting::none);
}

// mDBC's ghost-node interpolation runs in the step's region too.
TEST(ThreadIndependence, SameResultsWithModifiedWalls)
{
  expect_thread_independent(WallBoundary::mdbc, ParticleShifting::none);
}

TEST(ThreadIndependence, SameResultsWithParticleShifting)
{
  expect_thread_independent(WallBoundary::dbc, ParticleShifting::fickian);
  // Shifting is on: the particles end elsewhere than without it.
  const auto plain = run(1, false), shifted = run(1, false, WallBoundary::dbc, ParticleShifting::fickian);
  ASSERT_EQ(plain.state.size(), shifted.state.size());
  EXPECT_NE(plain.state, shifted.state);
}

// Water at rest in a 2-D tank under a uniform constant acceleration a along x (doc/validation.md
// §2): relative to the tank it is hydrostatic under the apparent gravity g' = g − a, so the
// free surface is a plane tilted by tan θ = a/g (high at the rear, −x) and the pressure is
// p = ρ0 |g'| δ, δ the depth normal to that plane, = ρ0 g (z_s(x) − z) with z_s the surface
// height above x. The Fourtakas diffusion keeps this state only when its hydrostatic
// correction uses g' (Fourtakas et al. 2019, Comput. Fluids 190, eq. 12–13, in the tank frame).
// The run starts from the tilted state (the lattice below the plane, its hydrostatic densities).
#include <seiche/base/physical_constants.h>
#include <seiche/sph/probes.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>

#include "tank_setup.h"

using namespace seiche::sph;

namespace
{
  constexpr double g = seiche::physical_constants::gravity, rho0 = 1000.;
  constexpr double length = 0.3, depth = 0.1, dx = 0.005;

  /// Surface height above x (tank frame) at rest relative to a tank accelerated by a, for a
  /// mean depth d.
  double tilted_surface(const double x, const double d, const double a) { return d - a / g * x; }

  /// Time averages over [0.3, 0.6] s (the acoustic ringing of the start averages out) of the
  /// surface at three stations and of the pressure at probes 20 mm above the bottom, at least
  /// 40 mm from a wall and 55 mm below the surface, in the tank accelerated by a along x.
  struct TankAverages
  {
    std::array<double, 3> surface{}, pressure{};
    /// Of the first wall layer of the rear (−x) and the front (+x) wall, from the bottom to
    /// 30 mm below the surface: the mean pressure of its particles and their mean position
    /// (tank frame).
    std::array<double, 2>          wall_pressure{};
    std::array<Eigen::Vector2d, 2> wall_position{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    std::size_t                    excluded = 0;
  };
  constexpr std::array<double, 3> x_probe{-0.075, 0., 0.075};
  constexpr double                z_probe = 0.02;

  TankAverages run_tank(const double a, const WallBoundary wall = WallBoundary::dbc)
  {
    const double    end_time = 0.6, average_from = 0.3;
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing  = dx;
    prm.speed_of_sound    = 10. * std::sqrt(g * tilted_surface(-0.5 * length, depth, 0.3 * g));
    prm.density_diffusion = DensityDiffusion::fourtakas;
    prm.wall_boundary     = wall;
    RectangularTank tank;
    tank.length = length;
    tank.height = 0.2;
    auto sph    = test_support::make_tank_simulation<2>(
      prm, tank, [a](const Eigen::Vector2d &p) { return p[1] < tilted_surface(p[0], depth, a); });
    sph->body(0).set_prescribed_motion([a](const double t) {
      RigidBodyState s;
      s.position = Eigen::Vector3d(0.5 * a * t * t, 0., 0.);
      s.velocity = Eigen::Vector3d(a * t, 0., 0.);
      return s;
    });
    sph->set_domain(Eigen::Vector2d(-0.25, -0.1), Eigen::Vector2d(0.25 + 0.5 * a * end_time * end_time, 0.3));
    sph->initialize(0.);

    TankAverages r;
    int          samples = 0;
    for (double t = average_from; t <= end_time + 1e-9; t += 0.02, ++samples)
      {
        sph->advance_to(t);
        for (int k = 0; k < 3; ++k)
          {
            r.surface[k] += ElevationProbe<2>(Eigen::Vector2d(x_probe[k], 0.), 0.2).measure(*sph);
            r.pressure[k] += PressureProbe<2>(Eigen::Vector2d(x_probe[k], z_probe)).measure(*sph);
          }
        std::array<double, 2>          p{};
        std::array<Eigen::Vector2d, 2> x{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
        std::array<int, 2>             n{};
        const RigidBodyState           state = sph->body(0).state_at(t);
        for (std::size_t i = 0; i < sph->n_particles(); ++i)
          {
            if (sph->is_fluid(i))
              continue;
            const Eigen::Vector2d b = DynamicBoundaryWall<2>::body_point(state, sph->position(i));
            const double          outside = std::abs(b[0]) - 0.5 * length;
            if (outside > 0 && outside < dx && b[1] > 0 && b[1] < tilted_surface(b[0], depth, a) - 0.03)
              {
                const int w = b[0] < 0 ? 0 : 1;
                p[w] += sph->pressure(i);
                x[w] += b;
                ++n[w];
              }
          }
        for (int w = 0; w < 2; ++w)
          {
            r.wall_pressure[w] += p[w] / n[w];
            r.wall_position[w] += x[w] / n[w];
          }
      }
    for (int w = 0; w < 2; ++w)
      {
        r.wall_pressure[w] /= samples;
        r.wall_position[w] /= samples;
      }
    for (int k = 0; k < 3; ++k)
      {
        r.surface[k] /= samples;
        r.pressure[k] /= samples;
      }
    r.excluded = sph->excluded_particles().count();
    return r;
  }

  /// ρ0 |g − a| × the depth normal to the tilted plane through the measured surface at the
  /// centre, at probe k.
  double hydrostatic_pressure(const TankAverages &r, const int k, const double a)
  {
    const double cos_theta    = g / std::hypot(g, a);
    const double normal_depth = (tilted_surface(x_probe[k], r.surface[1], a) - z_probe) * cos_theta;
    return rho0 * std::hypot(g, a) * normal_depth;
  }

  /// The tilted state's checks, the same for either wall. Tilt: tan θ = a/g from the two
  /// outer stations. Pressure: at Δx = 5 mm the SPH pressure of this tank at rest lies about
  /// 2 % above ρ0 g × depth, an offset of the resolution (the at-rest tank test allows 3 %),
  /// hence 2.5 % on the absolute value; relative to that same run at rest, the accelerated
  /// pressure must follow ρ0 |g − a| δ within 1 %: the part the tank-frame correction is
  /// responsible for. Nothing left the run.
  void expect_tilted_hydrostatic_state(const TankAverages &acc, const TankAverages &rest,
                                       const double a)
  {
    const double tan_theta = (acc.surface[0] - acc.surface[2]) / (x_probe[2] - x_probe[0]);
    EXPECT_NEAR(tan_theta, a / g, 0.03 * a / g);
    for (int k = 0; k < 3; ++k)
      {
        const double expected = hydrostatic_pressure(acc, k, a);
        EXPECT_NEAR(acc.pressure[k], expected, 0.025 * expected) << "x = " << x_probe[k];
        const double rest_ratio = rest.pressure[k] / hydrostatic_pressure(rest, k, 0.);
        EXPECT_NEAR(acc.pressure[k] / expected, rest_ratio, 0.01) << "x = " << x_probe[k];
      }
    EXPECT_EQ(acc.excluded, std::size_t{0});
    EXPECT_EQ(rest.excluded, std::size_t{0});
  }
} // namespace

TEST(AcceleratedTank, TiltedHydrostaticState)
{
  const double       a   = 0.3 * g;
  const TankAverages acc = run_tank(a), rest = run_tank(0.);
  expect_tilted_hydrostatic_state(acc, rest, a);
}

// The same with mDBC walls, whose pressure is the ghost node's continued into the wall by the
// apparent gravity g − a (weakly_compressible_sph.cc): they must keep the tilted state with the
// same bounds, and the first wall layer of the side walls must carry the tilted field itself.
// That layer reads 1.8 % above the field at rest; accelerated it must read the same within
// 0.8 % (measured +0.23 % rear, −0.50 % front; without the −a term −1.20 % and +2.17 %: the
// term is ρ0 a Δx there, 15 Pa on 400–870 Pa).
TEST(AcceleratedTank, TiltedHydrostaticStateWithModifiedWalls)
{
  const double       a   = 0.3 * g;
  const TankAverages acc = run_tank(a, WallBoundary::mdbc), rest = run_tank(0., WallBoundary::mdbc);
  expect_tilted_hydrostatic_state(acc, rest, a);
  // The wall particles' own pressure continues the tilted field into the walls,
  // ρ0 g (z_s(x) − z) at their mean position.
  for (int w = 0; w < 2; ++w)
    {
      const auto ratio = [&](const TankAverages &r, const double acceleration) {
        const Eigen::Vector2d x = r.wall_position[w];
        return r.wall_pressure[w] /
               (rho0 * g * (tilted_surface(x[0], r.surface[1], acceleration) - x[1]));
      };
      std::cout << (w == 0 ? "rear" : "front") << " wall: first layer / tilted field "
                << ratio(acc, a) << ", at rest " << ratio(rest, 0.) << std::endl;
      EXPECT_NEAR(ratio(acc, a), ratio(rest, 0.), 0.008);
    }
}

// The tank's acceleration the correction uses: exact for a prescribed constant acceleration
// (central difference of the velocity), Δv/Δt between two states set by a caller.
TEST(AcceleratedTank, BodyAcceleration)
{
  const double           a = 0.3 * g;
  DynamicBoundaryWall<2> wall("tank", {Eigen::Vector2d::Zero()}, RigidBodyState());
  wall.set_prescribed_motion([a](const double t) {
    RigidBodyState s;
    s.position = Eigen::Vector3d(0.5 * a * t * t, 0., 0.);
    s.velocity = Eigen::Vector3d(a * t, 0., 0.);
    return s;
  });
  EXPECT_NEAR(wall.acceleration_at(0.4).linear.x(), a, 1e-6 * a);
  EXPECT_NEAR(wall.acceleration_at(0.4).linear.z(), 0., 1e-9);

  RigidBodyState s;
  wall.set_state(1., s);
  EXPECT_EQ(wall.acceleration_at(1.).linear.norm(), 0.);
  s.velocity = Eigen::Vector3d(0.2, 0., -0.1);
  wall.set_state(1.1, s);
  EXPECT_NEAR(wall.acceleration_at(1.1).linear.x(), 2., 1e-12);
  EXPECT_NEAR(wall.acceleration_at(1.1).linear.z(), -1., 1e-12);
  wall.set_state(0.5, s); // the clock went back: a restart
  EXPECT_EQ(wall.acceleration_at(0.5).linear.norm(), 0.);
}

// A material point's acceleration in a rotating body, a_o + α × r + ω × (ω × r), against the
// second difference of its world position: a 2-D slice body that moves along x and turns about
// y with a growing rate, ω = α t, its origin accelerated by a.
TEST(AcceleratedTank, MaterialPointAccelerationOfATurningBody)
{
  const double alpha = 2., a = 1.5;
  const auto   motion = [=](const double t) {
    RigidBodyState s;
    s.position         = Eigen::Vector3d(0.5 * a * t * t, 0., 0.);
    s.velocity         = Eigen::Vector3d(a * t, 0., 0.);
    s.rotation         = Eigen::AngleAxisd(0.5 * alpha * t * t, Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.angular_velocity = Eigen::Vector3d(0., alpha * t, 0.);
    return s;
  };
  DynamicBoundaryWall<2> wall("tank", {Eigen::Vector2d::Zero()}, RigidBodyState());
  wall.set_prescribed_motion(motion);
  const double                t = 0.7, delta = 1e-4;
  const RigidBodyAcceleration acc = wall.acceleration_at(t);
  EXPECT_NEAR(acc.angular.y(), alpha, 1e-6 * alpha);
  const Eigen::Vector2d p(0.3, -0.2); // body frame
  const auto            world = [&](const double time) {
    return DynamicBoundaryWall<2>::world_point(motion(time), p);
  };
  const Eigen::Vector2d expected = (world(t + delta) - 2. * world(t) + world(t - delta)) / (delta * delta);
  const Eigen::Vector3d at       = acc.at(motion(t), to_3d<2>(world(t)));
  EXPECT_NEAR(at.x(), expected.x(), 1e-5 * expected.norm());
  EXPECT_NEAR(at.z(), expected.y(), 1e-5 * expected.norm());
  EXPECT_EQ(at.y(), 0.);

  // From two set_state calls.
  DynamicBoundaryWall<2> set("tank", {Eigen::Vector2d::Zero()}, RigidBodyState());
  set.set_state(1., motion(1.));
  set.set_state(1.2, motion(1.2));
  EXPECT_NEAR(set.acceleration_at(1.2).angular.y(), alpha, 1e-12);
}

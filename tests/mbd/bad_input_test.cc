// Bad input must stop with a message that names what is wrong: a joint on a body of another
// system, a redundant constraint set, a Newton failure (with the time), an unreachable leg.
#include <seiche/mbd/forces/bushing_force.h>
#include <seiche/mbd/generalized_alpha_integrator.h>
#include <seiche/mbd/joints/fixed_joint.h>
#include <seiche/mbd/joints/revolute_joint.h>
#include <seiche/mbd/joints/spherical_joint.h>
#include <seiche/mbd/stewart_platform.h>

#include <gtest/gtest.h>

using namespace seiche::mbd;

namespace
{
  /// Run `f` and return the message of the exception of type E it throws ("" if none).
  template <class E, class F>
  std::string message_of(F &&f)
  {
    try
      {
        f();
      }
    catch (const E &e)
      {
        return e.what();
      }
    return "";
  }

  bool contains(const std::string &text, const std::string &part)
  {
    return text.find(part) != std::string::npos;
  }
} // namespace

TEST(BadInput, JointOnABodyOutsideTheSystem)
{
  MultibodySystem system, other;
  auto           &stranger = other.add_rigid_body("stranger", 1.0, Eigen::Matrix3d::Identity(), {0, 0, 0});
  const std::string msg    = message_of<std::invalid_argument>([&] {
    system.add_constraint<SphericalJoint>("ball", system.ground().marker({0, 0, 0}),
                                          stranger.marker({0, 0, 0}));
  });
  EXPECT_TRUE(contains(msg, "ball") && contains(msg, "stranger") && contains(msg, "not part"))
    << msg;
  EXPECT_TRUE(contains(message_of<std::invalid_argument>([&] { system.body("tank"); }), "tank"));
}

TEST(BadInput, RedundantConstraintsAreNamed)
{
  MultibodySystem system;
  auto           &door = system.add_rigid_body("door", 10.0, Eigen::Matrix3d::Identity(), {0.5, 0, 0});
  system.add_constraint<RevoluteJoint>("hinge", system.ground().marker({0, 0, 0}),
                                       door.marker({-0.5, 0, 0}));
  // A ball joint on the hinge axis adds nothing new: its three equations are implied.
  system.add_constraint<SphericalJoint>("second hinge pin", system.ground().marker({0, 0, 0}),
                                        door.marker({-0.5, 0, 0}));
  GeneralizedAlphaIntegrator integrator(system, IntegratorSettings{});
  const std::string msg = message_of<std::invalid_argument>([&] { integrator.initialize(0); });
  EXPECT_TRUE(contains(msg, "redundant") && contains(msg, "second hinge pin")) << msg;
}

TEST(BadInput, NewtonFailureReportsTheTime)
{
  // A fast-spinning block on a very stiff bushing with a step of a tenth of a revolution:
  // the rotation per step is far outside what the Newton tangent describes.
  MultibodySystem system;
  system.set_gravity({0, 0, -9.81});
  auto &block = system.add_rigid_body("block", 2.0, box_inertia(2.0, {0.1, 0.2, 0.3}), {0, 0, 0});
  system.add_force<BushingForce>("mount", system.ground().marker({0, 0, 0}), block.marker({0, 0, 0}),
                                 BushingProperties::isotropic(1e10, 1e8, 0, 0));
  system.number_unknowns();
  block.velocity << 0, 0, 0, 300, 200, 100;
  IntegratorSettings s;
  s.time_step      = 5e-3;
  s.max_iterations = 8;
  GeneralizedAlphaIntegrator integrator(system, s);
  integrator.initialize(0);
  const std::string msg = message_of<std::runtime_error>([&] {
    for (int i = 0; i < 100; ++i)
      integrator.step();
  });
  EXPECT_TRUE(contains(msg, "did not converge") && contains(msg, "t = ")) << msg;
}

TEST(BadInput, UnreachableLegLengthIsReportedBeforeTheRun)
{
  MultibodySystem           system;
  StewartPlatformParameters p;
  p.geometry = StewartGeometry::from_circles(0.5, {-10, 10, 110, 130, 230, 250}, 0.3,
                                             {-50, 50, 70, 170, 190, 290}, 0.6);
  p.geometry.min_leg_length = 0.6;
  p.geometry.max_leg_length = 0.72;
  // A heave of 0.1 m needs about 0.77 m legs.
  auto heave = std::make_shared<HarmonicMotion>(
    std::vector<HarmonicMotion::Term>{{2, 0.1, 2.0, 0.0}}, 0.5, 2.0);
  StewartPlatform   platform(system, p, heave);
  const std::string msg =
    message_of<std::invalid_argument>([&] { platform.check_motion(5.0, 0.01); });
  EXPECT_TRUE(contains(msg, "leg") && contains(msg, "stroke") && contains(msg, "t = ")) << msg;
}

// Stewart–Gough kinematics against the reference table of doc/validation.md §6 (base radius 0.5 m,
// pairs at 0°, 120°, 240° ± 10°; platform radius 0.3 m, pairs at 60°, 180°, 300° ± 10°; home
// height 0.6 m), forward kinematics by round trip, and the C² ramp of doc/validation.md §1.
#include <seiche/mbd/platform_motion.h>
#include <seiche/mbd/stewart_kinematics.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace seiche::mbd;

namespace
{
  StewartGeometry reference_geometry()
  {
    return StewartGeometry::from_circles(0.5, {-10, 10, 110, 130, 230, 250}, 0.3,
                                         {-50, 50, 70, 170, 190, 290}, 0.6);
  }

  void expect_lengths(const LegLengths &l, const std::array<double, 6> &expected)
  {
    for (unsigned i = 0; i < 6; ++i)
      EXPECT_NEAR(l[i], expected[i], 1e-6) << "leg " << i + 1;
  }

  PlatformPose offset_pose(const StewartGeometry &g, const Eigen::Vector3d &t,
                           const Eigen::Vector3d &rpy)
  {
    return apply_offset(g.home(), PoseOffset{t, rpy});
  }
} // namespace

TEST(StewartKinematics, JointCoordinatesMatchTheReferenceTable)
{
  const StewartGeometry g = reference_geometry();
  EXPECT_NEAR(g.base_joints[0].x(), 0.492404, 1e-6);
  EXPECT_NEAR(g.base_joints[0].y(), -0.086824, 1e-6);
  EXPECT_NEAR(g.base_joints[3].x(), -0.321394, 1e-6);
  EXPECT_NEAR(g.base_joints[3].y(), 0.383022, 1e-6);
  EXPECT_NEAR(g.platform_joints[2].x(), 0.102606, 1e-6);
  EXPECT_NEAR(g.platform_joints[2].y(), 0.281908, 1e-6);
  EXPECT_NEAR(g.platform_joints[4].x(), -0.295442, 1e-6);
  EXPECT_NEAR(g.platform_joints[4].y(), -0.052094, 1e-6);
}

TEST(StewartKinematics, InverseKinematicsMatchesTheReferenceTable)
{
  const StewartGeometry g = reference_geometry();
  const double          home = 0.685701587, heave = 0.729853867;
  expect_lengths(inverse_kinematics(g, g.home()), {home, home, home, home, home, home});
  expect_lengths(inverse_kinematics(g, offset_pose(g, {0, 0, 0.05}, {0, 0, 0})),
                 {heave, heave, heave, heave, heave, heave});
  expect_lengths(inverse_kinematics(g, offset_pose(g, {0.05, 0, 0}, {0, 0, 0})),
                 {0.665379522, 0.665379522, 0.707140918, 0.689406857, 0.689406857, 0.707140918});
  expect_lengths(inverse_kinematics(g, offset_pose(g, {0, 0, 0}, {0, 0, 10 * M_PI / 180})),
                 {0.663469953, 0.712154279, 0.663469953, 0.712154279, 0.663469953, 0.712154279});
}

TEST(StewartKinematics, ForwardKinematicsRecoversThePose)
{
  const StewartGeometry g = reference_geometry();
  const PlatformPose    target =
    offset_pose(g, {0.03, -0.02, 0.04}, {4 * M_PI / 180, -3 * M_PI / 180, 7 * M_PI / 180});
  const PlatformPose found = forward_kinematics(g, inverse_kinematics(g, target), g.home());
  EXPECT_LT((found.position - target.position).norm(), 1e-10);
  EXPECT_LT(found.orientation.angularDistance(target.orientation), 1e-10);
}

TEST(StewartKinematics, UnreachableLengthsAreReported)
{
  const StewartGeometry g = reference_geometry();
  // Legs 1 and 2 start 0.174 m apart at the base and end 0.46 m apart on the platform:
  // lengths 0.3 m and 1.5 m cannot both hold.
  EXPECT_THROW(forward_kinematics(g, {0.3, 1.5, 0.3, 1.5, 0.3, 1.5}, g.home()), std::runtime_error);

  StewartGeometry limited = g;
  limited.min_leg_length  = 0.6;
  limited.max_leg_length  = 0.7;
  try
    {
      check_stroke(limited, inverse_kinematics(g, offset_pose(g, {0, 0, 0.05}, {0, 0, 0})), 2.5);
      FAIL() << "a heave beyond the stroke was accepted";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("leg 1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("t = 2.5"), std::string::npos) << e.what();
    }
}

TEST(PlatformMotion, RampIsC2AndTheSwayStartsAfterTheRest)
{
  EXPECT_DOUBLE_EQ(smooth_ramp(0.0), 0.0);
  EXPECT_DOUBLE_EQ(smooth_ramp(1.0), 1.0);
  EXPECT_DOUBLE_EQ(smooth_ramp(0.5), 0.5);
  // s′ = 30τ²(1 − τ)² and s″ = 60τ(1 − τ)(1 − 2τ) vanish at both ends.
  const double e = 1e-4;
  for (const double tau : {0.0, 1.0})
    {
      const double d1 = (smooth_ramp(tau + e) - smooth_ramp(tau - e)) / (2 * e);
      const double d2 = (smooth_ramp(tau + e) - 2 * smooth_ramp(tau) + smooth_ramp(tau - e)) / (e * e);
      EXPECT_NEAR(d1, 0.0, 1e-6);
      EXPECT_NEAR(d2, 0.0, 1e-2);
    }
  const double         A = 0.087, T = 1.12, t0 = 1.0;
  const HarmonicMotion sway({{0, A, T, 0}}, t0, T);
  EXPECT_EQ(sway.offset(0.9).translation.norm(), 0.0);
  const double t = t0 + 1.25 * T; // after the ramp: a crest of the sine
  EXPECT_NEAR(sway.offset(t).translation.x(), A, 1e-12);
  const HarmonicMotion abrupt({{0, A, T, 0}}, t0, 0.0);
  const double         v = (abrupt.offset(t0 + 1e-6).translation.x() - 0.0) / 1e-6;
  EXPECT_NEAR(v, A * 2 * M_PI / T, 1e-3); // the paper's velocity jump of 0.488 m/s
}

TEST(PlatformMotion, TableIsInterpolatedAndCheckedWhenRead)
{
  // A table of a C² curve sampled every 0.05 s: x = A s(t/2) (the ramp polynomial, at rest at
  // both ends), yaw = 2x. The spline reproduces it to the sampling's O(h⁴) and holds the
  // end pose outside the table.
  const std::string path = "motion_table_test.csv";
  const double      A    = 0.1;
  {
    std::ofstream out(path);
    out << "# a sampled ramp\ntime,x,y,z,roll,pitch,yaw\n";
    for (int i = 0; i <= 40; ++i)
      out << 0.05 * i << "," << A * smooth_ramp(0.025 * i) << ",0,0,0,0," << 2 * A * smooth_ramp(0.025 * i)
          << "\n";
  }
  const TabulatedMotion table(path);
  EXPECT_NEAR(table.offset(0.53).translation.x(), A * smooth_ramp(0.265), 1e-5);
  EXPECT_NEAR(table.offset(1.27).rotation.z(), 2 * A * smooth_ramp(0.635), 2e-5);
  EXPECT_NEAR(table.offset(5.0).translation.x(), A, 1e-15);
  EXPECT_NEAR(table.offset(-1.0).translation.x(), 0., 1e-15);
  {
    std::ofstream out(path);
    out << "0,0,0,0,0,0,0\n0,1,0,0,0,0,0\n1,1,0,0,0,0,0\n";
  }
  EXPECT_THROW(TabulatedMotion{path}, std::invalid_argument);
}

// Velocity and acceleration of the table's interpolation are continuous at the rows and at the
// held ends (one-sided differences agree), for a table that does not start at rest.
TEST(PlatformMotion, TableInterpolationIsC2)
{
  std::vector<double>                 t;
  std::vector<seiche::MotionTable::Vector6> v;
  for (int i = 0; i <= 12; ++i)
    {
      t.push_back(0.1 * i + 0.01 * (i % 3));
      seiche::MotionTable::Vector6 p = seiche::MotionTable::Vector6::Zero();
      p[0]                           = std::sin(3. * t.back());
      p[4]                           = 0.1 * std::cos(2. * t.back());
      v.push_back(p);
    }
  const seiche::MotionTable table(t, v);
  seiche::MotionTable::Vector6 p0, v0, a0, p1, v1, a1;
  for (const double knot : {t.front(), t[3], t[7], t.back()})
    {
      table.evaluate(knot - 1e-9, p0, v0, a0);
      table.evaluate(knot + 1e-9, p1, v1, a1);
      EXPECT_LT((p1 - p0).cwiseAbs().maxCoeff(), 1e-7) << knot;
      EXPECT_LT((v1 - v0).cwiseAbs().maxCoeff(), 1e-6) << knot;
      EXPECT_LT((a1 - a0).cwiseAbs().maxCoeff(), 1e-3) << knot; // jerk × 2e-9; a step is O(1)
    }
  table.evaluate(t[5], p0, v0, a0);
  EXPECT_NEAR(p0[0], std::sin(3. * t[5]), 1e-12); // through the rows
}

TEST(PlatformMotion, SineWithPhaseWithoutRampStartsAtItsValue)
{
  // x = A sin(ω(t − t₀) + π/2) without the ramp: a cosine, held at its crest A until t₀.
  const double         A = 0.05, T = 2.0, t0 = 0.5;
  const HarmonicMotion cosine({{0, A, T, M_PI / 2}}, t0, 0.0);
  EXPECT_NEAR(cosine.offset(0.0).translation.x(), A, 1e-15);
  EXPECT_NEAR(cosine.offset(t0 + T / 4).translation.x(), 0., 1e-15);
  EXPECT_NEAR(cosine.offset(t0 + T / 2).translation.x(), -A, 1e-15);
}

// Prescribed motions of a tank. The sway (doc/validation.md §1):
// x(t) = s((t − t0)/T_ramp) A sin(ω (t − t0) + φ) after rest until t0, with the C² amplitude
// ramp s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ over the first T_ramp (one period by default; T_ramp = 0
// gives the abrupt start of the paper; without the ramp x holds A sin φ until t0, so that a
// cosine, φ = π/2, starts at rest at its crest). A table (seiche/base/motion_table.h, the
// format the platform scenes read too): translation and roll, pitch, yaw against time.
#pragma once

#include <seiche/base/motion_table.h>
#include <seiche/sph/rigid_body_state.h>

#include <memory>

namespace seiche::sph
{
  class PrescribedSway
  {
  public:
    PrescribedSway(double amplitude, double period, double start_time, double ramp_time,
                   double phase = 0.);

    double displacement(double t) const;
    double velocity(double t) const;
    double acceleration(double t) const;

    /// The tank's state: origin at (x(t), 0, 0) + rest_position, no rotation.
    RigidBodyState state(double t) const;

    Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();

  private:
    /// Ramp value and its first two derivatives with respect to t.
    void ramp(double t, double &s, double &ds, double &dds) const;

    double amplitude, omega, start_time, ramp_time, phase;
  };

  /// The tank moved by a motion table: origin at rest_position + (x, y, z), rotation
  /// Rz(yaw) Ry(pitch) Rx(roll) (seiche/base/roll_pitch_yaw.h), velocities from the table's
  /// interpolation (continuous, as are the accelerations).
  class TabulatedTankMotion
  {
  public:
    explicit TabulatedTankMotion(std::shared_ptr<const MotionTable> table);

    RigidBodyState state(double t) const;

    Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();

  private:
    std::shared_ptr<const MotionTable> table;
  };
} // namespace seiche::sph

// What crosses the seam between the fluid and a rigid body (doc/design.md): the body's pose and
// velocity in, the fluid's force and moment on it out. Always 3-D world quantities; a 2-D run
// is a slice in the x–z plane and uses the x, z components and rotations about y.
// The orientation is a rotation matrix, not an Eigen::Quaterniond: a 32-byte fixed-size Eigen
// type has a different alignment in code built with and without -march=native (AVX), and this
// struct crosses between the two.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace seiche::sph
{
  struct RigidBodyState
  {
    Eigen::Vector3d    position         = Eigen::Vector3d::Zero(); ///< body-frame origin (m)
    Eigen::Matrix3d    rotation         = Eigen::Matrix3d::Identity(); ///< body to world
    Eigen::Vector3d    velocity         = Eigen::Vector3d::Zero(); ///< of the origin (m/s)
    Eigen::Vector3d    angular_velocity = Eigen::Vector3d::Zero(); ///< world axes (rad/s)

    /// The state a time `dt` later when velocity and angular velocity stay constant.
    RigidBodyState extrapolated(const double dt) const
    {
      RigidBodyState s = *this;
      s.position += velocity * dt;
      const double angle = angular_velocity.norm() * dt;
      if (angle > 0)
        s.rotation =
          Eigen::AngleAxisd(angle, angular_velocity.normalized()).toRotationMatrix() * rotation;
      return s;
    }
  };

  /// A rigid body's acceleration: of its body-frame origin and its angular acceleration, world
  /// axes.
  struct RigidBodyAcceleration
  {
    Eigen::Vector3d linear  = Eigen::Vector3d::Zero(); ///< of the origin (m/s²)
    Eigen::Vector3d angular = Eigen::Vector3d::Zero(); ///< (rad/s²)

    /// The acceleration of the body's material point at world position x in state s:
    /// a_o + α × r + ω × (ω × r), r = x − x_o.
    Eigen::Vector3d at(const RigidBodyState &s, const Eigen::Vector3d &x) const
    {
      const Eigen::Vector3d r = x - s.position;
      return linear + angular.cross(r) + s.angular_velocity.cross(s.angular_velocity.cross(r));
    }
  };

  /// Force (N) and moment (N m) of the fluid on a body, world axes, moment about the body-frame
  /// origin. 2-D runs give whole-body values (per unit breadth × breadth).
  struct Wrench
  {
    Eigen::Vector3d force  = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  };

  /// Time-weighted average of the wrench over the fluid sub-steps of a window (paper eq. 15):
  /// F = Σ F^n Δt^n / Σ Δt^n.
  class WrenchAverager
  {
  public:
    void add(const Wrench &w, const double dt)
    {
      sum.force += w.force * dt;
      sum.moment += w.moment * dt;
      duration += dt;
    }

    /// The average since the last reset (zero when nothing was added).
    Wrench average() const
    {
      Wrench a;
      if (duration > 0)
        {
          a.force  = sum.force / duration;
          a.moment = sum.moment / duration;
        }
      return a;
    }

    double window_length() const { return duration; }

    void reset()
    {
      sum      = Wrench();
      duration = 0;
    }

  private:
    Wrench sum;
    double duration = 0;
  };
} // namespace seiche::sph

// Rotations and rigid motions as Lie groups: the exponential maps that turn a velocity-like
// increment (in the body frame) into a new configuration. The integrator works in the Lie
// algebra so that unit quaternions never drift off the unit sphere (Brüls, Cardona and Arnold
// 2012, "Lie group generalized-α time integration of constrained flexible multibody systems").
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace seiche::mbd
{
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  /// The matrix [v]× with [v]× w = v × w.
  inline Eigen::Matrix3d skew(const Eigen::Vector3d &v)
  {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
  }

  /// exp: so(3) → SO(3) as a unit quaternion.
  Eigen::Quaterniond exp_rotation(const Eigen::Vector3d &theta);

  /// log: SO(3) → so(3), the rotation vector of R (|θ| ≤ π).
  Eigen::Vector3d log_rotation(const Eigen::Matrix3d &R);

  /// The left Jacobian V(θ) of SO(3): the translation part of exp on SE(3) is V(θ) Δx.
  Eigen::Matrix3d rotation_left_jacobian(const Eigen::Vector3d &theta);
} // namespace seiche::mbd

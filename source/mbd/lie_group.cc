#include <seiche/mbd/lie_group.h>

#include <cmath>

namespace seiche::mbd
{
  Eigen::Quaterniond exp_rotation(const Eigen::Vector3d &theta)
  {
    const double angle = theta.norm();
    // Second-order series below 1e-8 rad avoids 0/0; the error is O(angle³).
    if (angle < 1e-8)
      return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z())
        .normalized();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
  }

  Eigen::Vector3d log_rotation(const Eigen::Matrix3d &R)
  {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
  }

  Eigen::Matrix3d rotation_left_jacobian(const Eigen::Vector3d &theta)
  {
    const double          angle = theta.norm();
    const Eigen::Matrix3d S     = skew(theta);
    if (angle < 1e-5)
      return Eigen::Matrix3d::Identity() + 0.5 * S + S * S / 6.0;
    const double a2 = angle * angle;
    return Eigen::Matrix3d::Identity() + (1.0 - std::cos(angle)) / a2 * S +
           (angle - std::sin(angle)) / (a2 * angle) * S * S;
  }
} // namespace seiche::mbd

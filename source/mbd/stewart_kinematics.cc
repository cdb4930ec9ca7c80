#include <seiche/mbd/lie_group.h>
#include <seiche/mbd/stewart_kinematics.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace seiche::mbd
{
  StewartGeometry StewartGeometry::from_circles(const double                 base_radius,
                                                const std::array<double, 6> &base_deg,
                                                const double                 platform_radius,
                                                const std::array<double, 6> &platform_deg,
                                                const double                 home_height)
  {
    if (!(base_radius > 0) || !(platform_radius > 0) || !(home_height > 0))
      throw std::invalid_argument("Stewart platform: radii and home height must be > 0");
    StewartGeometry g;
    const double    deg = M_PI / 180.0;
    for (unsigned i = 0; i < 6; ++i)
      {
        g.base_joints[i] = base_radius * Eigen::Vector3d(std::cos(base_deg[i] * deg),
                                                         std::sin(base_deg[i] * deg), 0);
        g.platform_joints[i] =
          platform_radius *
          Eigen::Vector3d(std::cos(platform_deg[i] * deg), std::sin(platform_deg[i] * deg), 0);
      }
    g.home_height = home_height;
    return g;
  }

  PlatformPose StewartGeometry::home() const
  {
    return PlatformPose{Eigen::Vector3d(0, 0, home_height), Eigen::Quaterniond::Identity()};
  }

  LegLengths inverse_kinematics(const StewartGeometry &geometry, const PlatformPose &pose)
  {
    LegLengths lengths;
    for (unsigned i = 0; i < 6; ++i)
      lengths[i] = (pose.position + pose.orientation * geometry.platform_joints[i] -
                    geometry.base_joints[i])
                     .norm();
    return lengths;
  }

  void check_stroke(const StewartGeometry &geometry, const LegLengths &lengths, const double time)
  {
    for (unsigned i = 0; i < 6; ++i)
      if (!(lengths[i] >= geometry.min_leg_length && lengths[i] <= geometry.max_leg_length))
        {
          std::ostringstream msg;
          msg << "Stewart platform: leg " << i + 1 << " would need length " << lengths[i]
              << " m at t = " << time << " s, outside its stroke [" << geometry.min_leg_length
              << ", " << geometry.max_leg_length << "] m: the motion is not reachable";
          throw std::invalid_argument(msg.str());
        }
  }

  PlatformPose forward_kinematics(const StewartGeometry &geometry, const LegLengths &lengths,
                                  const PlatformPose &guess, const double tolerance)
  {
    PlatformPose pose = guess;
    double       residual_norm = 0;
    for (unsigned it = 0; it < 50; ++it)
      {
        Eigen::Matrix<double, 6, 1> r;
        Eigen::Matrix<double, 6, 6> J;
        for (unsigned i = 0; i < 6; ++i)
          {
            const Eigen::Vector3d Rb = pose.orientation * geometry.platform_joints[i];
            const Eigen::Vector3d l  = pose.position + Rb - geometry.base_joints[i];
            const double          L  = l.norm();
            const Eigen::Vector3d e  = l / L;
            r(i)                     = L - lengths[i];
            // δL = e·δp + (Rb × e)·δθ for a world-frame rotation increment δθ.
            J.block<1, 3>(i, 0) = e.transpose();
            J.block<1, 3>(i, 3) = Rb.cross(e).transpose();
          }
        residual_norm = r.lpNorm<Eigen::Infinity>();
        if (residual_norm < tolerance)
          return pose;
        const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(J);
        if (!lu.isInvertible())
          break;
        const Eigen::Matrix<double, 6, 1> dx = -lu.solve(r);
        pose.position += dx.head<3>();
        pose.orientation = (exp_rotation(dx.tail<3>()) * pose.orientation).normalized();
        if (!dx.allFinite())
          break;
      }
    std::ostringstream msg;
    msg << "Stewart forward kinematics: the leg lengths cannot be reached (Newton did not "
           "converge, length residual "
        << residual_norm << " m)";
    throw std::runtime_error(msg.str());
  }
} // namespace seiche::mbd

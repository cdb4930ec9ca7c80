#include <seiche/mbd/assembly.h>
#include <seiche/mbd/rigid_body.h>

#include <stdexcept>

namespace seiche::mbd
{
  RigidBody::RigidBody(std::string name, const double mass, const Eigen::Matrix3d &inertia)
    : Body(std::move(name), 6)
    , body_mass(mass)
    , body_inertia(inertia)
  {
    if (!(mass >= 0))
      throw std::invalid_argument("rigid body '" + this->name() + "': mass must be >= 0");
    this->mass.topLeftCorner<3, 3>()     = mass * Eigen::Matrix3d::Identity();
    this->mass.bottomRightCorner<3, 3>() = inertia;
  }

  void RigidBody::add_internal_forces(const Eigen::Vector3d &gravity,
                                      ForceAssembly         &assembly) const
  {
    const Eigen::Matrix3d R     = configuration.orientation.toRotationMatrix();
    const Eigen::Vector3d v     = velocity.head<3>();
    const Eigen::Vector3d omega = velocity.segment<3>(3);
    const Eigen::Vector3d weight_body = body_mass * (R.transpose() * gravity);

    // Newton–Euler in the body frame: m (v̇ + ω × v) = F, J ω̇ + ω × J ω = τ.
    Vector6d f;
    f.head<3>() = weight_body - body_mass * omega.cross(v);
    f.tail<3>() = -omega.cross(body_inertia * omega);
    assembly.add_force(*this, f);

    if (assembly.with_tangent())
      {
        Matrix6d K = Matrix6d::Zero();
        K.block<3, 3>(0, 3) = -skew(weight_body);
        Matrix6d C = Matrix6d::Zero();
        C.block<3, 3>(0, 0) = body_mass * skew(omega);
        C.block<3, 3>(0, 3) = -body_mass * skew(v);
        C.block<3, 3>(3, 3) = skew(omega) * body_inertia - skew(body_inertia * omega);
        assembly.add_tangent(*this, *this, K, C);
      }
  }

  MarkerKinematics RigidBody::marker_kinematics(const Marker &marker) const
  {
    const Eigen::Matrix3d R = configuration.orientation.toRotationMatrix();
    MarkerKinematics      k;
    k.position    = configuration.position + R * marker.position;
    k.orientation = R * marker.orientation;
    k.jacobian.setZero(6, 6);
    k.jacobian.block<3, 3>(0, 0) = R;
    k.jacobian.block<3, 3>(0, 3) = -R * skew(marker.position);
    k.jacobian.block<3, 3>(3, 3) = R;
    return k;
  }

  Marker RigidBody::marker(const Eigen::Vector3d &local_position,
                           const Eigen::Matrix3d &local_orientation)
  {
    return Marker{this, local_position, local_orientation, -1};
  }

  Marker RigidBody::marker_at_world(const Eigen::Vector3d &world_position,
                                    const Eigen::Matrix3d &world_orientation)
  {
    const Eigen::Matrix3d Rt = configuration.orientation.toRotationMatrix().transpose();
    return marker(Rt * (world_position - configuration.position), Rt * world_orientation);
  }

  Eigen::Matrix3d box_inertia(const double mass, const Eigen::Vector3d &size)
  {
    const Eigen::Vector3d s2 = size.cwiseProduct(size);
    return (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()))
      .asDiagonal();
  }
} // namespace seiche::mbd

#include <seiche/mbd/body.h>

namespace seiche::mbd
{
  Body::Body(std::string name, const unsigned n_velocities)
    : velocity(Eigen::VectorXd::Zero(n_velocities))
    , acceleration(Eigen::VectorXd::Zero(n_velocities))
    , pseudo_acceleration(Eigen::VectorXd::Zero(n_velocities))
    , mass(Eigen::MatrixXd::Zero(n_velocities, n_velocities))
    , body_name(std::move(name))
    , n_vel(n_velocities)
  {
    configuration.elastic = Eigen::VectorXd::Zero(n_velocities - 6);
  }

  void Body::set_configuration(const BodyConfiguration &start, const Eigen::VectorXd &delta)
  {
    const Eigen::Vector3d theta = delta.segment<3>(3);
    configuration.position =
      start.position + start.orientation * (rotation_left_jacobian(theta) * delta.head<3>());
    configuration.orientation = (start.orientation * exp_rotation(theta)).normalized();
    configuration.elastic     = start.elastic + delta.tail(n_vel - 6);
  }

  Eigen::Vector3d Body::linear_acceleration_world() const
  {
    return configuration.orientation *
           (acceleration.head<3>() + velocity.segment<3>(3).cross(velocity.head<3>()));
  }
} // namespace seiche::mbd

// A rigid body with its frame at the centre of mass: velocities w = (v, ω) in the body frame,
// mass matrix diag(m I, J) constant, gyroscopic terms from the Newton–Euler equations.
#pragma once

#include <seiche/mbd/body.h>

namespace seiche::mbd
{
  class RigidBody : public Body
  {
  public:
    /// `inertia` about the centre of mass in the body frame (kg m²).
    RigidBody(std::string name, double mass, const Eigen::Matrix3d &inertia);

    void add_internal_forces(const Eigen::Vector3d &gravity,
                             ForceAssembly         &assembly) const override;

    MarkerKinematics marker_kinematics(const Marker &marker) const override;

    /// A marker at `local_position` (body frame) with axes `local_orientation`.
    Marker marker(const Eigen::Vector3d &local_position,
                  const Eigen::Matrix3d &local_orientation = Eigen::Matrix3d::Identity());

    /// A marker at a world point with world axes, expressed in the current configuration.
    Marker marker_at_world(const Eigen::Vector3d &world_position,
                           const Eigen::Matrix3d &world_orientation = Eigen::Matrix3d::Identity());

    Eigen::Vector3d center_of_mass_world() const override { return configuration.position; }
    double          total_mass() const override { return body_mass; }
    const Eigen::Matrix3d &inertia() const { return body_inertia; }

  private:
    double          body_mass;
    Eigen::Matrix3d body_inertia;
  };

  /// Inertia of a homogeneous box about its centre (kg m²).
  Eigen::Matrix3d box_inertia(double mass, const Eigen::Vector3d &size);
} // namespace seiche::mbd

// A body of the multibody system: a reference frame (position and unit quaternion) and, for
// flexible bodies, elastic coordinates relative to it. Velocities are body-frame twists
// w = (v, ω) followed by elastic rates, so the mass matrix of every body is constant and the
// configuration is updated on the group R³ ⋊ SO(3) = SE(3) by its exponential map.
#pragma once

#include <seiche/mbd/lie_group.h>

#include <Eigen/Dense>

#include <string>

namespace seiche::mbd
{
  class Body;
  class ForceAssembly;

  /// A frame attached to a body, where joints and force elements act. For rigid bodies
  /// `position` and `orientation` are in the body frame; for flexible bodies `node` names the
  /// interface node (0 bottom, 1 top) and the marker sits at it with the node's orientation.
  struct Marker
  {
    Body           *body = nullptr;
    Eigen::Vector3d position    = Eigen::Vector3d::Zero();
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
    int             node        = -1;
  };

  /// World pose of a marker and its Jacobian: rows 0–2 map the body's velocity vector to the
  /// world velocity of the marker point, rows 3–5 to its world angular velocity.
  struct MarkerKinematics
  {
    Eigen::Vector3d position;
    Eigen::Matrix3d orientation;
    Eigen::MatrixXd jacobian;
  };

  struct BodyConfiguration
  {
    Eigen::Vector3d    position    = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::VectorXd    elastic;
  };

  class Body
  {
  public:
    Body(std::string name, unsigned n_velocities);
    virtual ~Body() = default;

    const std::string &name() const { return body_name; }
    unsigned           n_velocities() const { return n_vel; }

    /// A fixed body (the ground) carries no unknowns.
    bool is_fixed() const { return fixed; }
    void set_fixed(bool is_fixed) { fixed = is_fixed; }

    /// Index of the body's first unknown in the system vector (−1 for a fixed body); set by
    /// MultibodySystem when it numbers the unknowns.
    int  first_dof() const { return dof_offset; }
    void set_first_dof(const int offset) { dof_offset = offset; }

    /// The constant mass matrix in the body's velocity coordinates.
    const Eigen::MatrixXd &mass_matrix() const { return mass; }

    /// Add gravity, the gyroscopic (Kirchhoff) terms and the body's own elastic and damping
    /// forces to `assembly`.
    virtual void add_internal_forces(const Eigen::Vector3d &gravity,
                                     ForceAssembly         &assembly) const = 0;

    virtual MarkerKinematics marker_kinematics(const Marker &marker) const = 0;

    /// World position of a point given in body coordinates (rigid part of the motion).
    Eigen::Vector3d to_world(const Eigen::Vector3d &local) const
    {
      return configuration.position + configuration.orientation * local;
    }

    /// World position of the centre of mass, for the gravitational potential.
    virtual Eigen::Vector3d center_of_mass_world() const = 0;
    virtual double          total_mass() const = 0;
    virtual double          elastic_energy() const { return 0; }

    double kinetic_energy() const { return 0.5 * velocity.dot(mass * velocity); }

    /// q ← q₀ ∘ exp(Δ): SE(3) for the frame, addition for the elastic coordinates.
    void set_configuration(const BodyConfiguration &start, const Eigen::VectorXd &delta);

    /// World-frame velocity of the frame origin and angular velocity.
    Eigen::Vector3d linear_velocity_world() const
    {
      return configuration.orientation * velocity.head<3>();
    }
    Eigen::Vector3d angular_velocity_world() const
    {
      return configuration.orientation * velocity.segment<3>(3);
    }
    /// World-frame acceleration of the frame origin: R (v̇ + ω × v).
    Eigen::Vector3d linear_acceleration_world() const;

    BodyConfiguration configuration;
    Eigen::VectorXd   velocity;            ///< w = (v_body, ω_body, elastic rates)
    Eigen::VectorXd   acceleration;        ///< ẇ
    Eigen::VectorXd   pseudo_acceleration; ///< generalized-α auxiliary variable a

  protected:
    Eigen::MatrixXd mass;

  private:
    std::string body_name;
    unsigned    n_vel;
    bool        fixed      = false;
    int         dof_offset = -1;
  };
} // namespace seiche::mbd

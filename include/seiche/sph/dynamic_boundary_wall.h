// A rigid wall body made of dynamic-boundary-condition particles (Crespo et al. 2007; paper
// §3.2): several layers of particles that carry density and pressure like the fluid but move
// with the body, so the fluid is repelled by the pressure it builds up near them. The body's
// motion is either prescribed (a function of time) or set by a caller step by step (coupling);
// the body collects the fluid's force and moment on it (paper eq. 12–14) and their
// time-weighted average over a window of steps (eq. 15).
#pragma once

#include <seiche/sph/rigid_body_state.h>

#include <Eigen/Dense>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace seiche::sph
{
  template <int dim>
  class DynamicBoundaryWall
  {
  public:
    using Point = Eigen::Matrix<double, dim, 1>;
    using Box   = Eigen::AlignedBox<double, dim>;

    /// `body_frame_positions`: the wall particles in the body frame; `state`: the body at t0.
    DynamicBoundaryWall(std::string name, std::vector<Point> body_frame_positions,
                        const RigidBodyState &state);

    const std::string &name() const { return body_name; }

    /// Prescribe the motion: the body's state at any time.
    void set_prescribed_motion(std::function<RigidBodyState(double)> motion);

    /// The body's state at time t given by a caller; until the next call the body moves on
    /// with this velocity and angular velocity.
    void set_state(double t, const RigidBodyState &state);

    RigidBodyState state_at(double t) const;

    /// The body's acceleration at t (that of its body-frame origin and the angular one, world
    /// axes), from the velocities: a central difference of a prescribed motion's velocities,
    /// or the difference of the velocities of the last two states set over their time apart
    /// (the state given to the constructor counts as set at t = 0; zero when the clock went
    /// back; unchanged by a call at the same time).
    RigidBodyAcceleration acceleration_at(double t) const;

    /// Fluid particles found outside this box (body frame, grown by a tolerance) have
    /// penetrated the wall: at the start the run refuses to begin, later they are excluded
    /// (FluidParameters::max_excluded_fraction).
    void set_containment(const Box &inner_box) { containment = inner_box; }
    const std::optional<Box> &containment_box() const { return containment; }

    const std::vector<Point> &reference_positions() const { return reference; }

    /// The ghost nodes of the modified DBC (English et al. 2022), one per wall particle, in
    /// the body frame: each wall particle mirrored into the fluid across the boundary
    /// interface, x_g = x_w + 2 (distance to the interface) n with n the inward normal (at a
    /// corner the reflection through the corner, n diagonal). Only FluidParameters::
    /// WallBoundary::mdbc uses them; throws std::invalid_argument unless there is one per
    /// wall particle.
    void set_ghost_nodes(std::vector<Point> body_frame_ghost_nodes);
    const std::vector<Point> &ghost_nodes() const { return ghosts; }

    /// World position and velocity of a body-frame point for a given body state.
    static Point world_point(const RigidBodyState &s, const Point &body_point);
    static Point world_velocity(const RigidBodyState &s, const Point &world_position);
    static Point body_point(const RigidBodyState &s, const Point &world_position);

    /// The wrench of the latest step (its force evaluation at mid-step, with the penetration
    /// control's reactions, impulses over the step: spiky), and its eq. 15 accumulator.
    const Wrench &wrench() const { return latest; }
    void          record_wrench(const Wrench &w, double dt)
    {
      latest = w;
      averager.add(w, dt);
    }
    WrenchAverager       &window() { return averager; }
    const WrenchAverager &window() const { return averager; }

  private:
    std::string                            body_name;
    std::vector<Point>                     reference;
    std::vector<Point>                     ghosts;
    std::function<RigidBodyState(double)>  prescribed;
    double                                 set_time = 0;
    RigidBodyState                         set_state_value;
    RigidBodyAcceleration                  set_acceleration;
    std::optional<Box>                     containment;
    Wrench                                 latest;
    WrenchAverager                         averager;
  };

  /// The 3-D embedding of a point of a 2-D (x–z) slice or of a 3-D point.
  template <int dim>
  Eigen::Vector3d to_3d(const Eigen::Matrix<double, dim, 1> &p)
  {
    if constexpr (dim == 2)
      return Eigen::Vector3d(p[0], 0., p[1]);
    else
      return p;
  }

  template <int dim>
  Eigen::Matrix<double, dim, 1> from_3d(const Eigen::Vector3d &p)
  {
    if constexpr (dim == 2)
      return Eigen::Vector2d(p[0], p[2]);
    else
      return p;
  }
} // namespace seiche::sph

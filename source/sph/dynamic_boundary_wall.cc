#include <seiche/sph/dynamic_boundary_wall.h>

#include <stdexcept>

namespace seiche::sph
{
  template <int dim>
  DynamicBoundaryWall<dim>::DynamicBoundaryWall(std::string name,
                                                std::vector<Point> body_frame_positions,
                                                const RigidBodyState &state)
    : body_name(std::move(name))
    , reference(std::move(body_frame_positions))
    , set_state_value(state)
  {}

  template <int dim>
  void DynamicBoundaryWall<dim>::set_ghost_nodes(std::vector<Point> body_frame_ghost_nodes)
  {
    if (body_frame_ghost_nodes.size() != reference.size())
      throw std::invalid_argument("wall body '" + body_name + "': " +
                                  std::to_string(body_frame_ghost_nodes.size()) +
                                  " ghost nodes given for " + std::to_string(reference.size()) +
                                  " wall particles (one per particle needed)");
    ghosts = std::move(body_frame_ghost_nodes);
  }

  template <int dim>
  void DynamicBoundaryWall<dim>::set_prescribed_motion(std::function<RigidBodyState(double)> motion)
  {
    prescribed = std::move(motion);
  }

  template <int dim>
  void DynamicBoundaryWall<dim>::set_state(const double t, const RigidBodyState &state)
  {
    if (!prescribed && t > set_time)
      {
        set_acceleration.linear = (state.velocity - set_state_value.velocity) / (t - set_time);
        set_acceleration.angular =
          (state.angular_velocity - set_state_value.angular_velocity) / (t - set_time);
      }
    else if (prescribed || t < set_time)
      set_acceleration = RigidBodyAcceleration();
    prescribed      = nullptr;
    set_time        = t;
    set_state_value = state;
  }

  template <int dim>
  RigidBodyState DynamicBoundaryWall<dim>::state_at(const double t) const
  {
    return prescribed ? prescribed(t) : set_state_value.extrapolated(t - set_time);
  }

  template <int dim>
  RigidBodyAcceleration DynamicBoundaryWall<dim>::acceleration_at(const double t) const
  {
    if (!prescribed)
      return set_acceleration;
    // Central differences: their error, δ² v'''/6, is far below the terms' other errors for
    // any motion slower than δ; their round-off, ε |v| / δ, is ~1e-11 |v| per second.
    constexpr double      delta = 1e-5;
    const RigidBodyState  after = prescribed(t + delta), before = prescribed(t - delta);
    RigidBodyAcceleration a;
    a.linear  = (after.velocity - before.velocity) / (2. * delta);
    a.angular = (after.angular_velocity - before.angular_velocity) / (2. * delta);
    return a;
  }

  template <int dim>
  auto DynamicBoundaryWall<dim>::world_point(const RigidBodyState &s, const Point &p) -> Point
  {
    return from_3d<dim>(s.position + s.rotation * to_3d<dim>(p));
  }

  template <int dim>
  auto DynamicBoundaryWall<dim>::world_velocity(const RigidBodyState &s, const Point &x) -> Point
  {
    return from_3d<dim>(s.velocity + s.angular_velocity.cross(to_3d<dim>(x) - s.position));
  }

  template <int dim>
  auto DynamicBoundaryWall<dim>::body_point(const RigidBodyState &s, const Point &x) -> Point
  {
    return from_3d<dim>(s.rotation.transpose() * (to_3d<dim>(x) - s.position));
  }

  template class DynamicBoundaryWall<2>;
  template class DynamicBoundaryWall<3>;
} // namespace seiche::sph

#include <seiche/sph/dynamic_boundary_wall.h>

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
  void DynamicBoundaryWall<dim>::set_prescribed_motion(std::function<RigidBodyState(double)> motion)
  {
    prescribed = std::move(motion);
  }

  template <int dim>
  void DynamicBoundaryWall<dim>::set_state(const double t, const RigidBodyState &state)
  {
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

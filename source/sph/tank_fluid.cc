#include <seiche/sph/tank_fluid.h>

#include <sstream>
#include <stdexcept>

namespace seiche::sph
{
  template <int dim>
  unsigned add_tank_fluid(WeaklyCompressibleSPH<dim> &fluid, const RectangularTank &tank,
                          const double fill_depth, const RigidBodyState &tank_state,
                          const Eigen::AlignedBox3d &domain)
  {
    using Point          = Eigen::Matrix<double, dim, 1>;
    const auto particles = generate_tank_particles<dim>(tank, fluid.parameters(), fill_depth);
    std::vector<Point> world(particles.fluid_positions.size());
    for (std::size_t i = 0; i < world.size(); ++i)
      world[i] = DynamicBoundaryWall<dim>::world_point(tank_state, particles.fluid_positions[i]);
    fluid.add_fluid(world, particles.fluid_densities, particles.particle_mass);
    DynamicBoundaryWall<dim> walls("tank", particles.wall_positions, tank_state);
    walls.set_containment(particles.inner_box);
    walls.set_ghost_nodes(particles.wall_ghost_nodes);
    const unsigned b = fluid.add_wall_body(std::move(walls), particles.wall_densities,
                                           particles.particle_mass);
    fluid.set_domain(from_3d<dim>(domain.min()), from_3d<dim>(domain.max()));
    return b;
  }

  void require_tank_inside_domain(const Eigen::AlignedBox3d &domain, const RectangularTank &tank,
                                  const double wall_thickness, const int dim,
                                  const std::vector<RigidBodyState> &poses,
                                  const std::string                 &entry)
  {
    const Eigen::Vector3d lo(-0.5 * tank.length - wall_thickness, -0.5 * tank.breadth - wall_thickness,
                             -wall_thickness);
    const Eigen::Vector3d hi(0.5 * tank.length + wall_thickness, 0.5 * tank.breadth + wall_thickness,
                             tank.height + wall_thickness);
    for (const auto &s : poses)
      for (int corner = 0; corner < 8; ++corner)
        {
          const Eigen::Vector3d local(corner & 1 ? hi.x() : lo.x(), corner & 2 ? hi.y() : lo.y(),
                                      corner & 4 ? hi.z() : lo.z());
          const Eigen::Vector3d x = s.position + s.rotation * local;
          const bool inside = x.x() >= domain.min().x() && x.x() <= domain.max().x() &&
                              x.z() >= domain.min().z() && x.z() <= domain.max().z() &&
                              (dim == 2 || (x.y() >= domain.min().y() && x.y() <= domain.max().y()));
          if (!inside)
            {
              std::ostringstream msg;
              msg << "parameter '" << entry << "': the tank (with its wall particles) must lie "
                  << "inside the fluid domain at every pose of the motion, but its corner reaches ("
                  << x.x() << ", " << x.y() << ", " << x.z() << ") m";
              throw std::invalid_argument(msg.str());
            }
        }
  }

  template unsigned add_tank_fluid<2>(WeaklyCompressibleSPH<2> &, const RectangularTank &,
                                      double, const RigidBodyState &,
                                      const Eigen::AlignedBox3d &);
  template unsigned add_tank_fluid<3>(WeaklyCompressibleSPH<3> &, const RectangularTank &,
                                      double, const RigidBodyState &,
                                      const Eigen::AlignedBox3d &);
} // namespace seiche::sph

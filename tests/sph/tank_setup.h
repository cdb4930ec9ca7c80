// Shared by the SPH tests: a fluid in a fixed or moving rectangular tank, ready to run.
#pragma once

#include <seiche/base/physical_constants.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <cmath>
#include <functional>
#include <memory>

namespace seiche::sph::test_support
{
  /// The reference study's tank (doc/reference_study.md): 0.874 m long, 0.535 m high, a 2-D
  /// slice 0.07 m broad, filled to 75 %.
  constexpr double reference_length = 0.874, reference_height = 0.535,
                   reference_depth = 0.75 * 0.535, reference_breadth = 0.07;

  inline RectangularTank reference_tank()
  {
    RectangularTank tank;
    tank.length  = reference_length;
    tank.breadth = reference_breadth; // 3-D only
    tank.height  = reference_height;
    return tank;
  }

  /// Water in the reference tank's 2-D slice at spacing dx, c0 = 10 √(g d), the rest from
  /// `prm` (the DBC set unless given).
  inline FluidParameters reference_tank_fluid(const double    dx,
                                              FluidParameters prm = FluidParameters::dbc_set())
  {
    prm.particle_spacing = dx;
    prm.speed_of_sound   = 10. * std::sqrt(physical_constants::gravity * reference_depth);
    prm.breadth          = reference_breadth;
    return prm;
  }

  template <int dim>
  std::unique_ptr<WeaklyCompressibleSPH<dim>>
  make_tank_simulation(const FluidParameters &prm, const RectangularTank &tank,
                       const std::function<bool(const Eigen::Matrix<double, dim, 1> &)> &is_fluid,
                       const RigidBodyState &initial = RigidBodyState(),
                       const double          domain_margin = 0.1)
  {
    const TankParticles<dim> particles = generate_tank_particles<dim>(tank, prm, is_fluid);
    auto sph = std::make_unique<WeaklyCompressibleSPH<dim>>(prm);
    std::vector<Eigen::Matrix<double, dim, 1>> fluid;
    for (const auto &p : particles.fluid_positions)
      fluid.push_back(DynamicBoundaryWall<dim>::world_point(initial, p));
    sph->add_fluid(fluid, particles.fluid_densities, particles.particle_mass);
    DynamicBoundaryWall<dim> wall("tank", particles.wall_positions, initial);
    wall.set_containment(particles.inner_box);
    wall.set_ghost_nodes(particles.wall_ghost_nodes);
    sph->add_wall_body(std::move(wall), particles.wall_densities, particles.particle_mass);
    Eigen::Matrix<double, dim, 1> lo = particles.inner_box.min(), hi = particles.inner_box.max();
    lo.array() -= domain_margin;
    hi.array() += domain_margin;
    sph->set_domain(lo + from_3d<dim>(initial.position), hi + from_3d<dim>(initial.position));
    return sph;
  }
} // namespace seiche::sph::test_support

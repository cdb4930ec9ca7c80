// Particles of a rectangular tank: a fluid lattice at spacing Δx inside it and DBC wall layers
// around it, with the initial hydrostatic density field ρ = ρ0 (1 + ρ0 g (z_s − z)/B)^(1/γ)
// (z_s the top of the water column above the particle) so the run starts near equilibrium.
// Tank frame (doc/design.md): origin at the centre of the inner bottom face, x along the length,
// y the breadth (3-D), z up; a 2-D tank is the x–z slice.
#pragma once

#include <seiche/sph/fluid_parameters.h>

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace seiche::sph
{
  struct RectangularTank
  {
    double length  = 0.874; ///< inner, along x (m)
    double breadth = 0.07;  ///< inner, along y (m); 3-D only
    double height  = 0.535; ///< inner, along z (m)
    /// Layers of wall particles; 0: enough to cover the kernel support, ⌈2h/Δx⌉.
    unsigned int wall_layers = 0;

    /// Throws std::invalid_argument when Δx does not fit at least 4 particles along each side.
    void validate(double particle_spacing, int dim) const;

    /// Throws std::invalid_argument naming `what` when the tank-frame point p (x, y, z) is not
    /// inside the tank (y is not checked for a 2-D slice).
    void require_inside(const Eigen::Vector3d &p, const std::string &what, int dim) const;
  };

  /// Layers of DBC wall particles: the tank's own count, or enough to cover the kernel
  /// support 2h, ⌈2h/Δx⌉.
  template <int dim>
  unsigned int wall_layer_count(const RectangularTank &tank, const FluidParameters &prm)
  {
    return tank.wall_layers > 0 ?
             tank.wall_layers :
             static_cast<unsigned int>(std::ceil(2. * prm.smoothing_length<dim>() / prm.particle_spacing - 1e-9));
  }

  template <int dim>
  struct TankParticles
  {
    using Point = Eigen::Matrix<double, dim, 1>;
    std::vector<Point>  fluid_positions, wall_positions; ///< tank frame
    std::vector<double> fluid_densities, wall_densities;
    /// Per wall particle, its mDBC ghost node (DynamicBoundaryWall::set_ghost_nodes): the
    /// boundary interface is the inner box, Δx/2 beyond the innermost wall layer, and the
    /// ghost is the wall particle reflected through the nearest point of that box (a face,
    /// or at edges and corners the edge or corner itself: the normal points diagonally).
    std::vector<Point>  wall_ghost_nodes;
    double              particle_mass = 0; ///< ρ0 × lattice cell volume (per unit breadth in 2-D)
    Point               spacing;           ///< lattice spacing per axis, ≈ Δx, fitting the tank
    Eigen::AlignedBox<double, dim> inner_box;
  };

  /// The lattice points of the tank's inside for which `is_fluid` holds become fluid; those
  /// outside the inner box within the wall layers become wall particles.
  template <int dim>
  TankParticles<dim> generate_tank_particles(
    const RectangularTank &tank, const FluidParameters &parameters,
    const std::function<bool(const Eigen::Matrix<double, dim, 1> &)> &is_fluid);

  /// The common case: still water of the given depth (m).
  template <int dim>
  TankParticles<dim> generate_tank_particles(const RectangularTank &tank,
                                             const FluidParameters &parameters,
                                             double                 fill_depth);
} // namespace seiche::sph

#include <seiche/sph/tait_equation_of_state.h>
#include <seiche/sph/tank_particles.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace seiche::sph
{
  void RectangularTank::validate(const double dx, const int dim) const
  {
    const auto check = [&](const double extent, const std::string &name) {
      if (!(extent > 0))
        throw std::invalid_argument("tank " + name + " must be positive (got " +
                                    std::to_string(extent) + " m)");
      if (!(dx > 0) || std::round(extent / dx) < 4)
        throw std::invalid_argument("particle spacing " + std::to_string(dx) +
                                    " m is too coarse for the tank " + name + " of " +
                                    std::to_string(extent) + " m (at least 4 particles needed)");
    };
    check(length, "length");
    check(height, "height");
    if (dim == 3)
      check(breadth, "breadth");
  }

  void RectangularTank::require_inside(const Eigen::Vector3d &p, const std::string &what,
                                       const int dim) const
  {
    const bool inside = std::abs(p[0]) < 0.5 * length && p[2] > 0 && p[2] < height &&
                        (dim == 2 || std::abs(p[1]) < 0.5 * breadth);
    if (!inside)
      throw std::invalid_argument(what + " at (" + std::to_string(p[0]) + ", " +
                                  std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                                  ") m lies outside the tank (x in ±" +
                                  std::to_string(0.5 * length) + ", z in (0, " +
                                  std::to_string(height) + ") m)");
  }

  template <int dim>
  TankParticles<dim>
  generate_tank_particles(const RectangularTank &tank, const FluidParameters &prm,
                          const std::function<bool(const Eigen::Matrix<double, dim, 1> &)> &is_fluid)
  {
    using Point = Eigen::Matrix<double, dim, 1>;
    prm.validate();
    tank.validate(prm.particle_spacing, dim);
    const int    layers = int(wall_layer_count<dim>(tank, prm));

    TankParticles<dim> out;
    Point              lo, extent;
    if constexpr (dim == 2)
      {
        lo     = Point(-0.5 * tank.length, 0.);
        extent = Point(tank.length, tank.height);
      }
    else
      {
        lo     = Point(-0.5 * tank.length, -0.5 * tank.breadth, 0.);
        extent = Point(tank.length, tank.breadth, tank.height);
      }
    Eigen::Matrix<int, dim, 1> count;
    double                     volume = 1;
    for (int d = 0; d < dim; ++d)
      {
        count[d]       = int(std::round(extent[d] / prm.particle_spacing));
        out.spacing[d] = extent[d] / count[d];
        volume *= out.spacing[d];
      }
    out.particle_mass = prm.reference_density * volume;
    out.inner_box     = Eigen::AlignedBox<double, dim>(lo, lo + extent);

    // Walk the lattice (inner box plus the wall layers), z slowest.
    const auto point_of = [&](const Eigen::Matrix<int, dim, 1> &idx) {
      Point p;
      for (int d = 0; d < dim; ++d)
        p[d] = lo[d] + (idx[d] + 0.5) * out.spacing[d];
      return p;
    };
    std::vector<Eigen::Matrix<int, dim, 1>> fluid_index, wall_index;
    Eigen::Matrix<int, dim, 1>              idx = Eigen::Matrix<int, dim, 1>::Constant(-layers);
    while (true)
      {
        bool inside = true;
        for (int d = 0; d < dim; ++d)
          inside = inside && idx[d] >= 0 && idx[d] < count[d];
        if (!inside)
          wall_index.push_back(idx);
        else if (is_fluid(point_of(idx)))
          fluid_index.push_back(idx);
        int d = 0;
        for (; d < dim; ++d)
          {
            if (++idx[d] < count[d] + layers)
              break;
            idx[d] = -layers;
          }
        if (d == dim)
          break;
      }
    if (fluid_index.empty())
      throw std::invalid_argument("tank particles: the fluid region holds no lattice point");

    // Top of the water column above each horizontal lattice position.
    const auto column_key = [&](Eigen::Matrix<int, dim, 1> i) {
      long key = 0;
      for (int d = dim - 2; d >= 0; --d)
        key = key * (count[d] + 1) + std::clamp(i[d], 0, count[d] - 1);
      return key;
    };
    std::map<long, double> column_top;
    for (const auto &i : fluid_index)
      {
        const double top = point_of(i)[dim - 1] + 0.5 * out.spacing[dim - 1];
        auto [it, fresh] = column_top.emplace(column_key(i), top);
        if (!fresh)
          it->second = std::max(it->second, top);
      }
    const TaitEquationOfState eos(prm.reference_density, prm.speed_of_sound, prm.gamma);
    const double              g = std::abs(prm.gravity[2]);
    const auto density_at = [&](const Eigen::Matrix<int, dim, 1> &i) {
      const auto it = column_top.find(column_key(i));
      if (it == column_top.end())
        return prm.reference_density;
      const double depth = it->second - point_of(i)[dim - 1];
      return depth > 0 ? eos.density(prm.reference_density * g * depth) : prm.reference_density;
    };
    for (const auto &i : fluid_index)
      {
        out.fluid_positions.push_back(point_of(i));
        out.fluid_densities.push_back(density_at(i));
      }
    for (const auto &i : wall_index)
      {
        const Point x = point_of(i);
        out.wall_positions.push_back(x);
        out.wall_densities.push_back(density_at(i));
        const Point nearest = x.cwiseMax(out.inner_box.min()).cwiseMin(out.inner_box.max());
        out.wall_ghost_nodes.push_back(2. * nearest - x);
      }
    return out;
  }

  template <int dim>
  TankParticles<dim> generate_tank_particles(const RectangularTank &tank,
                                             const FluidParameters &prm, const double fill_depth)
  {
    if (!(fill_depth > 0) || fill_depth > tank.height)
      throw std::invalid_argument("fill depth " + std::to_string(fill_depth) +
                                  " m must lie in (0, tank height " + std::to_string(tank.height) +
                                  " m]");
    return generate_tank_particles<dim>(
      tank, prm, [fill_depth](const Eigen::Matrix<double, dim, 1> &p) { return p[dim - 1] < fill_depth; });
  }

  template TankParticles<2> generate_tank_particles<2>(
    const RectangularTank &, const FluidParameters &,
    const std::function<bool(const Eigen::Matrix<double, 2, 1> &)> &);
  template TankParticles<3> generate_tank_particles<3>(
    const RectangularTank &, const FluidParameters &,
    const std::function<bool(const Eigen::Matrix<double, 3, 1> &)> &);
  template TankParticles<2> generate_tank_particles<2>(const RectangularTank &,
                                                       const FluidParameters &, double);
  template TankParticles<3> generate_tank_particles<3>(const RectangularTank &,
                                                       const FluidParameters &, double);
} // namespace seiche::sph

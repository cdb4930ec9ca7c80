#include <seiche/sph/probes.h>

#include <limits>

namespace seiche::sph
{
  template <int dim>
  Eigen::Matrix<double, dim, 1> probe_world_point(const WeaklyCompressibleSPH<dim> &sph,
                                                  const int body,
                                                  const Eigen::Matrix<double, dim, 1> &p)
  {
    if (body < 0)
      return p;
    return DynamicBoundaryWall<dim>::world_point(sph.body(body).state_at(sph.time()), p);
  }

  template <int dim>
  double PressureProbe<dim>::measure(const WeaklyCompressibleSPH<dim> &sph) const
  {
    double sum_pw = 0, sum_w = 0;
    sph.for_each_fluid_particle_near(probe_world_point(sph, body, point),
                                     [&](const std::size_t j, const double r) {
                                       const double w =
                                         sph.kernel_value(r) * sph.mass(j) / sph.density(j);
                                       sum_pw += sph.pressure(j) * w;
                                       sum_w += w;
                                     });
    return sum_w > 0 ? sum_pw / sum_w : 0.;
  }

  template <int dim>
  double ElevationProbe<dim>::measure(const WeaklyCompressibleSPH<dim> &sph) const
  {
    const double dz       = 0.25 * sph.parameters().particle_spacing;
    const auto   fraction = [&](const double z) {
      Point p = base;
      p[dim - 1] += z;
      double s = 0;
      sph.for_each_fluid_particle_near(probe_world_point(sph, body, p),
                                       [&](const std::size_t j, const double r) {
                                         s += sph.kernel_value(r) * sph.mass(j) / sph.density(j);
                                       });
      return s;
    };
    double above = fraction(z_extent);
    for (double z = z_extent - dz; z >= 0; z -= dz)
      {
        const double here = fraction(z);
        if (here >= 0.5)
          {
            // Linear interpolation of the 1/2 crossing between z and z + dz.
            const double s = above < 0.5 ? (here - 0.5) / (here - above) : 0.;
            return base[dim - 1] + z + s * dz;
          }
        above = here;
      }
    return base[dim - 1];
  }

  template <int dim>
  double surge_front_position(const WeaklyCompressibleSPH<dim> &sph, const int body,
                              const double x_wall)
  {
    const RigidBodyState s     = sph.body(body).state_at(sph.time());
    double               front = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < sph.n_particles(); ++i)
      if (sph.is_fluid(i))
        {
          const double x = DynamicBoundaryWall<dim>::body_point(s, sph.position(i))[0];
          if (x <= front)
            continue;
          bool has_neighbour = false;
          sph.for_each_fluid_particle_near(sph.position(i), [&](const std::size_t j, double) {
            has_neighbour = has_neighbour || j != i;
          });
          if (has_neighbour)
            front = x;
        }
    return front - x_wall;
  }

  template class PressureProbe<2>;
  template class PressureProbe<3>;
  template class ElevationProbe<2>;
  template class ElevationProbe<3>;
  template double surge_front_position<2>(const WeaklyCompressibleSPH<2> &, int, double);
  template double surge_front_position<3>(const WeaklyCompressibleSPH<3> &, int, double);
  template Eigen::Matrix<double, 2, 1> probe_world_point<2>(const WeaklyCompressibleSPH<2> &, int,
                                                            const Eigen::Matrix<double, 2, 1> &);
  template Eigen::Matrix<double, 3, 1> probe_world_point<3>(const WeaklyCompressibleSPH<3> &, int,
                                                            const Eigen::Matrix<double, 3, 1> &);
} // namespace seiche::sph

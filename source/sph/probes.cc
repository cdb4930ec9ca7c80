#include <seiche/sph/probes.h>

#include <algorithm>
#include <cmath>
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
  PatchPressureProbe<dim>::PatchPressureProbe(const Point &centre, const Point &t1,
                                              const Point &t2, const double size,
                                              const double spacing, const int body)
  {
    const int n  = size > 0 ? std::max(1, int(std::ceil(size / spacing - 1e-9))) : 1;
    const int n2 = dim == 3 ? n : 1;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n2; ++k)
        {
          Point p = centre + ((i + 0.5) / n - 0.5) * size * t1;
          if (dim == 3)
            p += ((k + 0.5) / n2 - 0.5) * size * t2;
          points.emplace_back(p, body);
        }
  }

  template <int dim>
  double PatchPressureProbe<dim>::measure(const WeaklyCompressibleSPH<dim> &sph) const
  {
    double sum = 0;
    for (const PressureProbe<dim> &p : points)
      sum += p.measure(sph);
    return sum / points.size();
  }

  template <int dim>
  double ElevationProbe<dim>::measure(const WeaklyCompressibleSPH<dim> &sph) const
  {
    const double dz       = 0.25 * sph.parameters().particle_spacing;
    const auto   fraction = [&](const double z) {
      Point p = base;
      p[dim - 1] += z;
      return fluid_fraction(sph, probe_world_point(sph, body, p));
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
  double fluid_fraction(const WeaklyCompressibleSPH<dim> &sph, const Eigen::Matrix<double, dim, 1> &x)
  {
    double s = 0;
    sph.for_each_fluid_particle_near(x, [&](const std::size_t j, const double r) {
      s += sph.kernel_value(r) * sph.mass(j) / sph.density(j);
    });
    return s;
  }

  template <int dim>
  double surge_front_position(const WeaklyCompressibleSPH<dim> &sph, const int body,
                              const double x_wall, const double z_bed)
  {
    const RigidBodyState s     = sph.body(body).state_at(sph.time());
    double               x_max = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < sph.n_particles(); ++i)
      if (sph.is_fluid(i))
        x_max = std::max(x_max, DynamicBoundaryWall<dim>::body_point(s, sph.position(i))[0]);
    const double h    = sph.smoothing_length();
    const double step = 0.25 * sph.parameters().particle_spacing;
    Eigen::Matrix<double, dim, 1> p = Eigen::Matrix<double, dim, 1>::Zero();
    p[dim - 1]                      = z_bed + h;
    double beyond                   = 0; // the fraction one step further out
    for (double x = x_max + 2. * h; x >= x_wall; x -= step)
      {
        p[0]              = x;
        const double here = fluid_fraction(sph, DynamicBoundaryWall<dim>::world_point(s, p));
        if (here >= 0.5)
          return x + step * (here - 0.5) / (here - beyond) - x_wall;
        beyond = here;
      }
    return 0.;
  }

  template class PressureProbe<2>;
  template class PressureProbe<3>;
  template class PatchPressureProbe<2>;
  template class PatchPressureProbe<3>;
  template class ElevationProbe<2>;
  template class ElevationProbe<3>;
  template double surge_front_position<2>(const WeaklyCompressibleSPH<2> &, int, double, double);
  template double surge_front_position<3>(const WeaklyCompressibleSPH<3> &, int, double, double);
  template double fluid_fraction<2>(const WeaklyCompressibleSPH<2> &, const Eigen::Matrix<double, 2, 1> &);
  template double fluid_fraction<3>(const WeaklyCompressibleSPH<3> &, const Eigen::Matrix<double, 3, 1> &);
  template Eigen::Matrix<double, 2, 1> probe_world_point<2>(const WeaklyCompressibleSPH<2> &, int,
                                                            const Eigen::Matrix<double, 2, 1> &);
  template Eigen::Matrix<double, 3, 1> probe_world_point<3>(const WeaklyCompressibleSPH<3> &, int,
                                                            const Eigen::Matrix<double, 3, 1> &);
} // namespace seiche::sph

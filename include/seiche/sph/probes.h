// Measurements in a running simulation, at points fixed in a body's frame (the tank) or in
// the world. With DBC the fluid keeps a gap of about 1.5h from the walls, so a pressure probe
// "on" a wall is placed that far inside the fluid (DualSPHysics practice, doc/validation.md §2).
#pragma once

#include <seiche/sph/weakly_compressible_sph.h>

#include <string>
#include <vector>

namespace seiche::sph
{
  /// A named measuring point in a tank's frame (origin at the centre of the inner bottom face).
  struct TankPoint
  {
    std::string     name;
    Eigen::Vector3d point; ///< m; a wave gauge's z is unused, y is unused in 2-D
  };

  /// Pressure at a point: the Shepard-normalised kernel interpolation over the fluid
  /// particles, Σ p_j W_j V_j / Σ W_j V_j; 0 Pa when no fluid particle is within the support.
  template <int dim>
  class PressureProbe
  {
  public:
    using Point = Eigen::Matrix<double, dim, 1>;
    /// `point` in the frame of wall body `body` (or the world frame for body < 0).
    PressureProbe(const Point &point, int body = 0)
      : point(point)
      , body(body)
    {}

    double measure(const WeaklyCompressibleSPH<dim> &sph) const;

    Point point;
    int   body;
  };

  /// A pressure sensor of finite size, as experiments have (a transducer's membrane averages
  /// the pressure over its face): the mean of PressureProbe readings at points spread evenly
  /// over a patch centred at `centre`, a segment of length `size` along `t1` in 2-D, a square
  /// size × size spanned by `t1` and `t2` in 3-D (body frame; t1, t2 unit vectors), one point
  /// per `spacing` or less along each side; size 0 is a point probe. A dry point reads 0 Pa,
  /// so a half-wetted sensor reads about half the pressure, as a membrane does.
  template <int dim>
  class PatchPressureProbe
  {
  public:
    using Point = Eigen::Matrix<double, dim, 1>;
    PatchPressureProbe(const Point &centre, const Point &t1, const Point &t2, double size,
                       double spacing, int body = 0);

    double measure(const WeaklyCompressibleSPH<dim> &sph) const;

    std::vector<PressureProbe<dim>> points;
  };

  /// Free-surface elevation along a vertical line of a body frame: the highest z at which the
  /// kernel-interpolated fluid fraction Σ V_j W_j reaches 1/2, searched from z_top down.
  template <int dim>
  class ElevationProbe
  {
  public:
    using Point = Eigen::Matrix<double, dim, 1>;
    /// `base`: the line's lowest point in the body frame; it runs up to base + z_extent e_z.
    ElevationProbe(const Point &base, double z_extent, int body = 0)
      : base(base)
      , z_extent(z_extent)
      , body(body)
    {}

    /// Elevation in the body frame (m); the base's z when the line holds no fluid.
    double measure(const WeaklyCompressibleSPH<dim> &sph) const;

    Point  base;
    double z_extent;
    int    body;
  };

  /// Surge front of a dam break on the bed z = z_bed (body frame), measured from x_wall: the
  /// largest x at which the kernel fluid fraction Σ V_j W(|p − x_j|) reaches 1/2 on the line
  /// z = z_bed + h (in 3-D at y = 0), searched from beyond the furthest fluid particle back
  /// towards the wall in steps of Δx/4 and interpolated linearly. One h above the bed, a
  /// layer of water on the bed fills more than half of the kernel support in spite of the
  /// DBC gap; a tongue thinner than about h, or single particles ahead of it, do not count,
  /// so the front converges with Δx instead of running ahead with the thinnest resolved film
  /// (doc/validation.md §3). 0 when no point of the line reaches 1/2.
  template <int dim>
  double surge_front_position(const WeaklyCompressibleSPH<dim> &sph, int body, double x_wall,
                              double z_bed = 0.);

  /// The kernel fluid fraction Σ_j (m_j/ρ_j) W(|x − x_j|) over the fluid at world point x.
  template <int dim>
  double fluid_fraction(const WeaklyCompressibleSPH<dim> &sph, const Eigen::Matrix<double, dim, 1> &x);

  /// World position of a body-frame point at the simulation's current time.
  template <int dim>
  Eigen::Matrix<double, dim, 1> probe_world_point(const WeaklyCompressibleSPH<dim> &sph, int body,
                                                  const Eigen::Matrix<double, dim, 1> &p);
} // namespace seiche::sph

// The 2-D dam-break experiment of Martin and Moyce: J. C. Martin and W. J. Moyce (1952), "An
// experimental study of the collapse of liquid columns on a rigid horizontal plane", Phil.
// Trans. R. Soc. A 244, 312–324. The one copy of their surge-front table, used by the dam-break
// scene, the tests and the benchmarks (doc/validation.md §3).
//
// The table is their n² = 2 case: a column a wide and 2a high (a = 2.25 in = 0.05715 m), its
// front at x from the wall it stood against, Z = x/a, against T = n t √(g/a) = t √(2g/a); not
// their square column a × a (n = 1).
#pragma once

#include <seiche/sph/probes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace seiche::sph
{
  /// a of the experiment (m): 2.25 in.
  constexpr double martin_moyce_column_width = 2.25 * 0.0254;

  /// Dimensionless time T = t √(2g/a) and surge front Z = x/a of the n² = 2 column.
  constexpr std::array<double, 15> martin_moyce_T = {
    {0.41, 0.84, 1.19, 1.43, 1.63, 1.83, 1.98, 2.20, 2.32, 2.51, 2.65, 2.83, 2.98, 3.11, 3.33}};
  constexpr std::array<double, 15> martin_moyce_Z = {
    {1.11, 1.22, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67, 3.89, 4.11}};

  /// The time t (s) of the table's T for column width a (m) under gravity g (m/s²).
  inline double martin_moyce_time(const double T, const double a, const double g)
  {
    return T * std::sqrt(a / (2. * g));
  }

  /// Advances a dam break of column width a (standing against the wall at x = wall, on the
  /// bed z = z_bed) through the table's times and hands each one to
  /// report(T, Z measured, Z of the table); the front is sph::surge_front_position's.
  template <class Simulation, class Report>
  void run_through_martin_moyce(Simulation &sph, const double a, const double wall,
                                const double g, Report &&report, const double z_bed = 0.)
  {
    for (std::size_t k = 0; k < martin_moyce_T.size(); ++k)
      {
        sph.advance_to(martin_moyce_time(martin_moyce_T[k], a, g));
        report(martin_moyce_T[k], surge_front_position(sph, 0, wall, z_bed) / a,
               martin_moyce_Z[k]);
      }
  }

  struct MartinMoyceComparison
  {
    int    points_compared      = 0; ///< table times inside the record
    double mean_abs_front_error = 0; ///< mean |Z − Z_table| over them (0 if none)
    double mean_front_error     = 0; ///< mean Z − Z_table, the signed lead (0 if none)
    double max_abs_front_error  = 0; ///< max |Z − Z_table|
    /// Per compared table point: T, t (s), Z of the table, Z measured, Z − Z_table.
    std::vector<double> T, t, Z_table, Z, dZ;
  };

  /// A recorded front x(t) (m from the wall) against the table: x interpolated linearly at
  /// each table time the record spans.
  inline MartinMoyceComparison compare_with_martin_moyce(const std::vector<double> &t,
                                                         const std::vector<double> &x,
                                                         const double a, const double g)
  {
    MartinMoyceComparison c;
    for (std::size_t k = 0; k < martin_moyce_T.size(); ++k)
      {
        const double tk = martin_moyce_time(martin_moyce_T[k], a, g);
        for (std::size_t i = 1; i < t.size(); ++i)
          if (t[i - 1] <= tk && tk <= t[i])
            {
              const double s  = (tk - t[i - 1]) / (t[i] - t[i - 1]);
              const double Z  = ((1 - s) * x[i - 1] + s * x[i]) / a;
              const double dZ = Z - martin_moyce_Z[k];
              c.T.push_back(martin_moyce_T[k]);
              c.t.push_back(tk);
              c.Z_table.push_back(martin_moyce_Z[k]);
              c.Z.push_back(Z);
              c.dZ.push_back(dZ);
              c.mean_abs_front_error += std::abs(dZ);
              c.mean_front_error += dZ;
              c.max_abs_front_error = std::max(c.max_abs_front_error, std::abs(dZ));
              ++c.points_compared;
              break;
            }
      }
    if (c.points_compared > 0)
      {
        c.mean_abs_front_error /= c.points_compared;
        c.mean_front_error /= c.points_compared;
      }
    return c;
  }
} // namespace seiche::sph

// Evaluation of published references shared by the SPH tests and benchmarks (the dam-break
// table is the library's, seiche/sph/dam_break_reference.h; periods of a record come from
// seiche/sph/oscillation_fit.h).
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace seiche::sph::references
{
  /// Amplitude of the forcing harmonic in a forced response y(t): the least-squares fit of
  /// a sin ωs + b cos ωs + c sin ω₁s + e cos ω₁s + f, s = t − t0, whose ω₁ terms take the free
  /// oscillation the start leaves; returns √(a² + b²).
  inline double forced_harmonic_amplitude(const std::vector<double> &t, const std::vector<double> &y,
                                          const double t0, const double omega, const double omega_free)
  {
    Eigen::MatrixXd M(t.size(), 5);
    Eigen::VectorXd v(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      {
        const double s = t[i] - t0;
        M.row(i) << std::sin(omega * s), std::cos(omega * s), std::sin(omega_free * s),
          std::cos(omega_free * s), 1.;
        v[i] = y[i];
      }
    const Eigen::VectorXd c = M.colPivHouseholderQr().solve(v);
    return std::hypot(c[0], c[1]);
  }
} // namespace seiche::sph::references

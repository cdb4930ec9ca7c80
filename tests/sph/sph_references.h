// Evaluation of published references shared by the SPH tests and benchmarks (the dam-break
// table is the library's, seiche/sph/dam_break_reference.h).
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace seiche::sph::references
{
  /// Period 2π/ω of the least-squares fit a sin ωt + b cos ωt + c + e t to a record (the
  /// linear trend absorbs a slow drift of the mean level), by a golden-section search on ω in
  /// [omega_lo, omega_hi].
  inline double fitted_period(const std::vector<double> &t, const std::vector<double> &y,
                              double omega_lo, double omega_hi)
  {
    const auto residual = [&](const double omega) {
      Eigen::MatrixXd M(t.size(), 4);
      Eigen::VectorXd v(t.size());
      for (std::size_t i = 0; i < t.size(); ++i)
        {
          M.row(i) << std::sin(omega * t[i]), std::cos(omega * t[i]), 1., t[i];
          v[i] = y[i];
        }
      return (M * M.colPivHouseholderQr().solve(v) - v).squaredNorm();
    };
    const double golden = 0.5 * (std::sqrt(5.) - 1.);
    for (int it = 0; it < 60; ++it)
      {
        const double a = omega_hi - golden * (omega_hi - omega_lo);
        const double b = omega_lo + golden * (omega_hi - omega_lo);
        if (residual(a) < residual(b))
          omega_hi = b;
        else
          omega_lo = a;
      }
    return 2. * M_PI / (0.5 * (omega_lo + omega_hi));
  }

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

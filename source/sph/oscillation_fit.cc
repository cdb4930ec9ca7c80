#include <seiche/sph/kernels.h>
#include <seiche/sph/oscillation_fit.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace seiche::sph
{
  namespace
  {
    struct LinearFit
    {
      double              residual2 = 0;
      std::vector<double> coefficients;
    };

    /// Solves the small dense system A x = b (n ≤ 10) by Gaussian elimination with partial
    /// pivoting. Hand-written: Eigen's decompositions under the sph module's -march=native
    /// draw warnings from GCC 12's AVX-512 headers.
    std::vector<double> solve_small(std::vector<double> A, std::vector<double> b)
    {
      const std::size_t n = b.size();
      for (std::size_t c = 0; c < n; ++c)
        {
          std::size_t pivot = c;
          for (std::size_t r = c + 1; r < n; ++r)
            if (std::abs(A[r * n + c]) > std::abs(A[pivot * n + c]))
              pivot = r;
          for (std::size_t k = 0; k < n; ++k)
            std::swap(A[c * n + k], A[pivot * n + k]);
          std::swap(b[c], b[pivot]);
          const double diagonal = A[c * n + c];
          if (diagonal == 0.)
            continue;
          for (std::size_t r = c + 1; r < n; ++r)
            {
              const double f = A[r * n + c] / diagonal;
              for (std::size_t k = c; k < n; ++k)
                A[r * n + k] -= f * A[c * n + k];
              b[r] -= f * b[c];
            }
        }
      std::vector<double> x(n, 0.);
      for (std::size_t c = n; c-- > 0;)
        {
          double s = b[c];
          for (std::size_t k = c + 1; k < n; ++k)
            s -= A[c * n + k] * x[k];
          x[c] = A[c * n + c] != 0. ? s / A[c * n + c] : 0.;
        }
      return x;
    }

    /// The least-squares fit of the model's linear coefficients for given ω and λ, by the
    /// normal equations (a handful of well-separated columns: well conditioned).
    LinearFit solve_linear(const std::vector<double> &t, const std::vector<double> &y,
                           const double omega, const double lambda,
                           const std::vector<double> &ratios, const std::vector<double> &fixed)
    {
      const std::size_t   columns = 4 + 2 * ratios.size() + 2 * fixed.size();
      const std::size_t   first_fixed = 2 + 2 * ratios.size();
      std::vector<double> normal(columns * columns, 0.), rhs(columns, 0.), row(columns);
      const auto          fill_row = [&](const std::size_t i) {
        const double envelope = std::exp(-lambda * (t[i] - t.front()));
        row[0]                = envelope * std::sin(omega * t[i]);
        row[1]                = envelope * std::cos(omega * t[i]);
        for (std::size_t k = 0; k < ratios.size(); ++k)
          {
            row[2 + 2 * k] = std::sin(ratios[k] * omega * t[i]);
            row[3 + 2 * k] = std::cos(ratios[k] * omega * t[i]);
          }
        for (std::size_t k = 0; k < fixed.size(); ++k)
          {
            row[first_fixed + 2 * k]     = std::sin(fixed[k] * t[i]);
            row[first_fixed + 2 * k + 1] = std::cos(fixed[k] * t[i]);
          }
        row[columns - 2] = 1.;
        row[columns - 1] = t[i] - t.front();
      };
      for (std::size_t i = 0; i < t.size(); ++i)
        {
          fill_row(i);
          for (std::size_t a = 0; a < columns; ++a)
            {
              rhs[a] += row[a] * y[i];
              for (std::size_t b = 0; b < columns; ++b)
                normal[a * columns + b] += row[a] * row[b];
            }
        }
      LinearFit fit;
      fit.coefficients = solve_small(normal, rhs);
      for (std::size_t i = 0; i < t.size(); ++i)
        {
          fill_row(i);
          double r = y[i];
          for (std::size_t c = 0; c < columns; ++c)
            r -= row[c] * fit.coefficients[c];
          fit.residual2 += r * r;
        }
      return fit;
    }

    /// Golden-section search for the minimum of f on [lo, hi].
    template <class F>
    double golden_minimum(const F &f, double lo, double hi, const int iterations)
    {
      const double golden = 0.5 * (std::sqrt(5.) - 1.);
      double       a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
      double       fa = f(a), fb = f(b);
      for (int it = 0; it < iterations; ++it)
        if (fa < fb)
          {
            hi = b;
            b  = a;
            fb = fa;
            a  = hi - golden * (hi - lo);
            fa = f(a);
          }
        else
          {
            lo = a;
            a  = b;
            fa = fb;
            b  = lo + golden * (hi - lo);
            fb = f(b);
          }
      return 0.5 * (lo + hi);
    }
  } // namespace

  OscillationFit fit_oscillation(const std::vector<double> &t, const std::vector<double> &y,
                                 const double omega_lo, const double omega_hi,
                                 const OscillationFitOptions &options)
  {
    const std::size_t n_parameters =
      6 + 2 * options.frequency_ratios.size() + 2 * options.fixed_frequencies.size();
    if (t.size() != y.size() || t.size() < 2 * n_parameters)
      throw std::invalid_argument("fit_oscillation: the record needs as many values as times "
                                  "and at least twice as many as fitted parameters");
    if (!(omega_hi > omega_lo && omega_lo > 0))
      throw std::invalid_argument("fit_oscillation: needs 0 < omega_lo < omega_hi");
    const auto best_lambda = [&](const double omega) {
      if (!options.decay)
        return 0.;
      return golden_minimum(
        [&](const double lambda) {
          return solve_linear(t, y, omega, lambda, options.frequency_ratios,
                              options.fixed_frequencies)
            .residual2;
        },
        -options.decay_bound, options.decay_bound, 40);
    };
    const auto residual = [&](const double omega) {
      return solve_linear(t, y, omega, best_lambda(omega), options.frequency_ratios,
                          options.fixed_frequencies)
        .residual2;
    };
    // A scan first: with further modes the residual has several minima over a wide bracket.
    constexpr int scan = 48;
    const double  step = (omega_hi - omega_lo) / scan;
    int           best = 0;
    double        best_residual = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= scan; ++k)
      if (const double r = residual(omega_lo + k * step); r < best_residual)
        {
          best_residual = r;
          best          = k;
        }
    const double lo    = omega_lo + std::max(best - 1, 0) * step;
    const double hi    = omega_lo + std::min(best + 1, scan) * step;
    OscillationFit fit;
    fit.omega      = golden_minimum(residual, lo, hi, 50);
    fit.period     = 2. * pi / fit.omega;
    fit.decay_rate = best_lambda(fit.omega);
    const LinearFit linear = solve_linear(t, y, fit.omega, fit.decay_rate,
                                          options.frequency_ratios, options.fixed_frequencies);
    fit.amplitude = std::hypot(linear.coefficients[0], linear.coefficients[1]);
    for (std::size_t k = 0; k < options.frequency_ratios.size(); ++k)
      fit.mode_amplitudes.push_back(
        std::hypot(linear.coefficients[2 + 2 * k], linear.coefficients[3 + 2 * k]));
    const std::size_t first_fixed = 2 + 2 * options.frequency_ratios.size();
    for (std::size_t k = 0; k < options.fixed_frequencies.size(); ++k)
      fit.fixed_amplitudes.push_back(std::hypot(linear.coefficients[first_fixed + 2 * k],
                                                linear.coefficients[first_fixed + 2 * k + 1]));
    fit.rms_residual = std::sqrt(linear.residual2 / double(t.size()));
    return fit;
  }

  double zero_crossing_period(const std::vector<double> &t, const std::vector<double> &y)
  {
    if (t.size() != y.size() || t.size() < 3)
      return 0.;
    // The linear trend, by least squares (closed form).
    const std::size_t n  = t.size();
    double            mt = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        mt += t[i] / double(n);
        my += y[i] / double(n);
      }
    double stt = 0, sty = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        stt += (t[i] - mt) * (t[i] - mt);
        sty += (t[i] - mt) * (y[i] - my);
      }
    const double        slope = stt > 0 ? sty / stt : 0.;
    std::vector<double> crossings;
    for (std::size_t i = 1; i < n; ++i)
      {
        const double a = y[i - 1] - my - slope * (t[i - 1] - mt);
        const double b = y[i] - my - slope * (t[i] - mt);
        if ((a < 0) != (b < 0))
          crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
      }
    if (crossings.size() < 3)
      return 0.;
    return 2. * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  }
} // namespace seiche::sph

// The frequency of a recorded oscillation (a free-sloshing elevation or momentum record):
// least-squares fits of sinusoids with a trend, optionally with further modes at given
// frequency ratios and an exponential decay of the first, and the period from zero crossings.
// Used to measure the free-sloshing period of the SPH tank (doc/validation.md §2,
// benchmarks/sph/README.md).
#pragma once

#include <vector>

namespace seiche::sph
{
  struct OscillationFitOptions
  {
    /// Frequencies of further modes as multiples of the fitted one (e.g. ω3/ω1 of linear
    /// theory for a sloshing record): each adds a sine and a cosine at r ω.
    std::vector<double> frequency_ratios;
    /// Fixed angular frequencies (rad/s) of further components, e.g. a forcing: each adds a
    /// sine and a cosine at that frequency.
    std::vector<double> fixed_frequencies;
    /// Fit e^(−λ (t − t_first)) on the first mode (λ searched in [−decay_bound, decay_bound]
    /// 1/s); without it λ = 0.
    bool   decay       = false;
    double decay_bound = 2.;
  };

  struct OscillationFit
  {
    double omega      = 0; ///< rad/s of the first mode
    double period     = 0; ///< 2π/ω (s)
    double decay_rate = 0; ///< λ (1/s); the damping ratio is λ/ω
    double amplitude  = 0; ///< of the first mode at t_first
    /// Amplitudes of the further modes, in the order of frequency_ratios.
    std::vector<double> mode_amplitudes;
    /// Amplitudes of the fixed-frequency components, in the order of fixed_frequencies.
    std::vector<double> fixed_amplitudes;
    double rms_residual = 0;
  };

  /// Least-squares fit of y(t) = e^(−λ(t−t_first)) (a sin ωt + b cos ωt)
  /// + Σ_k (a_k sin r_k ωt + b_k cos r_k ωt) + Σ_l (c_l sin ω_l t + d_l cos ω_l t) + c + e t, the linear parameters solved for each
  /// ω and λ, ω searched in [omega_lo, omega_hi] (a scan of the residual, then a golden-section
  /// refinement around its minimum). Throws std::invalid_argument for records too short to fit.
  OscillationFit fit_oscillation(const std::vector<double> &t, const std::vector<double> &y,
                                 double omega_lo, double omega_hi,
                                 const OscillationFitOptions &options = {});

  /// The period from the zero crossings of y less its least-squares linear trend (crossings
  /// located by linear interpolation): twice the mean spacing between the first and the last
  /// crossing. 0 when fewer than 3 crossings.
  double zero_crossing_period(const std::vector<double> &t, const std::vector<double> &y);
} // namespace seiche::sph

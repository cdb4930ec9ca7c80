// Forced sway of the reference tank, 2-D slice, small amplitude away from resonance, against
// linear potential theory (Faltinsen and Timokha 2009, ch. 5; doc/validation.md §2): the tank
// sways as x = A sin ω(t − t0) (A = 5 mm, T = 1.5 s against T1 = 1.119 s, C² ramp over one
// period after 0.5 s at rest, Δx = 8 mm). After the ramp the horizontal fluid force on the
// tank is the forcing harmonic, of amplitude m A ω² [1 + Σ_{n odd} (m_n/m) ω²/(ω_n² − ω²)],
// plus the free sloshing the start leaves, at the natural frequencies (mode 1 at ω1, mode 3 at
// ω3 = 1.83 ω1), weakly damped. A least-squares fit of that form, the free mode's frequency
// fitted. Targets, held by the library's defaults (mDBC walls, h/Δx = 1.70, no artificial
// viscosity): the forcing harmonic within 5 % of theory, the free mode-1 frequency within
// 1.5 % of ω1. The DBC set (FluidParameters::dbc_set(), the coupled scenes' walls) misses
// them at Δx = 8 mm: the free mode comes out 5.6 % high (its surface moves a few millimetres,
// below Δx, the regime where the free-sloshing period runs short, benchmarks/sph/README.md),
// and the forcing harmonic 8.5 % low, which is what the modal sum gives with that detuned ω1
// (within 1 %). So its test checks: the forcing harmonic within 5 % of the modal sum with the
// fitted ω1 (the linear response is that of the code's own first mode), and ω1 within 7 % and
// the forcing harmonic within 12 % of linear theory, bounds set by that known bias.
#include <seiche/base/physical_constants.h>
#include <seiche/sph/linear_sloshing.h>
#include <seiche/sph/oscillation_fit.h>

#include <gtest/gtest.h>

#include <iostream>

#include "forced_sway_setup.h"

using namespace seiche::sph;

namespace
{
  struct ForcedSwayResult
  {
    double harmonic, linear, detuned, omega, omega_linear;
  };

  /// The tank swayed with A = 5 mm, T = 1.5 s after 0.5 s at rest at Δx = 8 mm, Fx fitted after
  /// the ramp over 4.5 s; the forcing harmonic against linear theory (`linear`) and against the
  /// same modal sum with the fitted first mode (`detuned`).
  ForcedSwayResult forced_sway(FluidParameters prm, const char *label)
  {
    constexpr double L = test_support::reference_length, d = test_support::reference_depth,
                     B = test_support::reference_breadth;
    const double     g = seiche::physical_constants::gravity;
    const double     A = 0.005, T = 1.5, t0 = 0.5;
    const double     w      = 2. * M_PI / T;
    const auto       record = test_support::forced_sway_record(prm, A, T, t0, 4.5);
    const double     w1     = linear_sloshing_frequency(1, L, d, g);
    const double     w3     = linear_sloshing_frequency(3, L, d, g);
    OscillationFitOptions options;
    options.frequency_ratios  = {w3 / w1};
    options.fixed_frequencies = {w};
    options.decay             = true;
    const OscillationFit fit  = fit_oscillation(record.s, record.fx, 0.8 * w1, 1.25 * w1, options);

    const double m       = 1000. * L * B * d;
    const double bracket = sway_force_amplification(L, d, w, g);
    // The same modal sum with the fitted ω1 in place of the linear one (mode 1's term, sloshing
    // mass m1/m = 8 tanh(k1 d)/(π² k1 d)).
    const double k1 = M_PI / L, m1 = 8. * std::tanh(k1 * d) / (M_PI * M_PI * k1 * d);
    const ForcedSwayResult r{
      fit.fixed_amplitudes[0], bracket * m * A * w * w,
      (bracket + m1 * w * w * (1. / (fit.omega * fit.omega - w * w) - 1. / (w1 * w1 - w * w))) * m *
        A * w * w,
      fit.omega, w1};
    std::cout << label << ", forced sway T = " << T << " s: forcing harmonic " << r.harmonic
              << " N (linear theory " << r.linear << " N, " << 100. * (r.harmonic / r.linear - 1.)
              << " %; with the fitted first mode " << r.detuned << " N, "
              << 100. * (r.harmonic / r.detuned - 1.) << " %); free mode 1 " << fit.omega
              << " rad/s (linear " << w1 << " rad/s, " << 100. * (fit.omega / w1 - 1.)
              << " %), damping ratio " << fit.decay_rate / fit.omega << "\n";
    return r;
  }
} // namespace

TEST(ForcedSway, DefaultsMeetLinearTheory)
{
  const ForcedSwayResult r = forced_sway(test_support::reference_tank_fluid(0.008, FluidParameters()),
                                         "defaults (mDBC, h/dx 1.70, alpha 0)");
  EXPECT_NEAR(r.harmonic, r.linear, 0.05 * r.linear);
  EXPECT_NEAR(r.omega, r.omega_linear, 0.015 * r.omega_linear);
}

TEST(ForcedSway, DbcSetCarriesTheKnownPeriodBias)
{
  const ForcedSwayResult r =
    forced_sway(test_support::reference_tank_fluid(0.008, FluidParameters::dbc_set()), "DBC set");
  EXPECT_NEAR(r.harmonic, r.detuned, 0.05 * r.detuned);
  EXPECT_NEAR(r.harmonic, r.linear, 0.12 * r.linear);
  EXPECT_NEAR(r.omega, r.omega_linear, 0.07 * r.omega_linear);
}

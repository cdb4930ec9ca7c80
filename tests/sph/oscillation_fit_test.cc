// seiche::sph::fit_oscillation and zero_crossing_period on synthetic records whose frequencies,
// decay and amplitudes are known exactly: a decaying mode with a weaker mode at 1.83 ω, a
// constant and a drift, sampled as the free-sloshing benchmark samples (every 0.01 s); and the
// same free mode beside a forcing of fixed frequency.
#include <seiche/sph/oscillation_fit.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seiche::sph;

TEST(OscillationFit, DecayingModeWithSecondModeAndTrend)
{
  const double        omega = 5.6, lambda = 0.08, ratio = 1.83;
  std::vector<double> t, y;
  for (int k = 0; k <= 600; ++k)
    {
      const double s = 0.01 * k;
      t.push_back(s);
      y.push_back(0.02 * std::exp(-lambda * s) * std::sin(omega * s + 0.3) +
                  0.003 * std::cos(ratio * omega * s - 1.) + 0.001 - 0.0002 * s);
    }
  OscillationFitOptions options;
  options.frequency_ratios = {ratio};
  options.decay            = true;
  const OscillationFit fit = fit_oscillation(t, y, 0.8 * omega, 1.25 * omega, options);
  EXPECT_NEAR(fit.omega, omega, 1e-5 * omega);
  EXPECT_NEAR(fit.decay_rate, lambda, 1e-4);
  EXPECT_NEAR(fit.amplitude, 0.02, 1e-6);
  ASSERT_EQ(fit.mode_amplitudes.size(), 1u);
  EXPECT_NEAR(fit.mode_amplitudes[0], 0.003, 1e-6);
  EXPECT_LT(fit.rms_residual, 1e-8);
  // Zero crossings of the same record: the second mode and the decay bias them a little.
  EXPECT_NEAR(zero_crossing_period(t, y), 2. * M_PI / omega, 0.01 * 2. * M_PI / omega);
}

TEST(OscillationFit, FreeModeBesideAFixedForcing)
{
  const double        forcing = 2. * M_PI / 1.5, omega = 5.6;
  std::vector<double> t, y;
  for (int k = 0; k <= 500; ++k)
    {
      const double s = 1. + 0.01 * k;
      t.push_back(s);
      y.push_back(7. * std::sin(forcing * s + 0.2) + 1.5 * std::exp(-0.05 * (s - 1.)) *
                                                       std::cos(omega * s) + 240.);
    }
  OscillationFitOptions options;
  options.fixed_frequencies = {forcing};
  options.decay             = true;
  const OscillationFit fit  = fit_oscillation(t, y, 0.8 * omega, 1.25 * omega, options);
  EXPECT_NEAR(fit.omega, omega, 1e-5 * omega);
  ASSERT_EQ(fit.fixed_amplitudes.size(), 1u);
  EXPECT_NEAR(fit.fixed_amplitudes[0], 7., 1e-5);
  EXPECT_NEAR(fit.amplitude, 1.5, 1e-5);
}

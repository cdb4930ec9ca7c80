// Per-period peaks of a run and the verdict's design stress, on a synthetic run: cell F1's
// hot-spot stress is 16 MPa at rest plus a_k sin²(π τ) in period k (τ the phase in the
// period), so its period peaks are 16 MPa + a_k, known; a one-sample spike on F2 shows the
// low-pass (zero-phase Butterworth, 10 Hz) removing ringing that the raw peak keeps.
#include <seiche/rig/period_peaks.h>
#include <seiche/rig/rig_assessment.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seiche;

namespace
{
  const std::vector<double> dynamic = {4.1e6, 5.3e6, 4.6e6, 6.2e6, 4.9e6, 5.0e6};

  rig::MotionSchedule schedule()
  {
    rig::MotionSchedule s;
    s.rest = 1, s.period = 1.12, s.ramp_periods = 1, s.n_periods = 6;
    return s;
  }

  rig::RunResult synthetic_run()
  {
    const rig::MotionSchedule s = schedule();
    rig::RunResult            r;
    r.has_stress       = true;
    r.static_von_mises = {16e6, 15e6, 15e6, 15e6};
    const unsigned per_period = 1120; // Δt = 1 ms
    for (unsigned k = 0; k < 6; ++k)
      for (unsigned j = 0; j < per_period; ++j)
        {
          const double tau = double(j) / per_period;
          r.steady_times.push_back(s.steady_start() + (k * per_period + j) * 1e-3);
          r.signed_stress[0].push_back(16e6 + dynamic[k] * std::pow(std::sin(M_PI * tau), 2));
          const bool spike = k == 2 && j == 300;
          r.signed_stress[1].push_back(-(15e6 + (spike ? 8e6 : 0.)));
          r.signed_stress[2].push_back(15e6);
          r.signed_stress[3].push_back(15e6);
        }
    r.steady_times.push_back(s.end_time());
    for (unsigned i = 0; i < 4; ++i)
      r.signed_stress[i].push_back(r.signed_stress[i].back());
    r.peak_von_mises = 23e6;
    r.steady_duration = s.steady_duration();
    return r;
  }
} // namespace

TEST(PeriodPeaks, PeaksMeansDeadLoadAndLowPass)
{
  const rig::PeriodPeaks p = rig::period_peaks(synthetic_run(), schedule(), rig::PeriodPeakSettings());
  ASSERT_EQ(p.n_periods, 6u);
  double mean = 0;
  for (unsigned k = 0; k < 6; ++k)
    {
      EXPECT_NEAR(p.cell_peaks[0][k], 16e6 + dynamic[k], 1e-6 * dynamic[k]);
      EXPECT_NEAR(p.peaks[k], k == 2 ? 23e6 : 16e6 + dynamic[k], 1e-6 * dynamic[k]);
      // sin² at 1/T = 0.89 Hz passes the 10 Hz low-pass (gain 1 − 6e-5); the period-to-period
      // change of a_k leaks a little; the spike (1 ms, 8 MPa) is cut to a few per cent.
      EXPECT_NEAR(p.cell_peaks_low_passed[0][k], 16e6 + dynamic[k], 0.01 * dynamic[k]);
      EXPECT_NEAR(p.peaks_low_passed[k], 16e6 + dynamic[k], 0.01 * dynamic[k]);
      mean += (k == 2 ? 23e6 : 16e6 + dynamic[k]) / 6;
    }
  EXPECT_LT(p.cell_peaks_low_passed[1][2], 15e6 + 0.1 * 8e6);
  EXPECT_NEAR(p.moments.mean, mean, 1e-6 * mean);
  EXPECT_DOUBLE_EQ(p.static_stress, 16e6);
  EXPECT_NEAR(p.dynamic_mean(), mean - 16e6, 1e-6 * mean);
  EXPECT_NEAR(p.extreme, 23e6, 1);
  ASSERT_TRUE(p.design);
  const auto d = assessment::gumbel_design_value(p.peaks, 6, 0.95);
  EXPECT_DOUBLE_EQ(p.design->value, d.value);
  EXPECT_DOUBLE_EQ(p.design->n_blocks, 6);

  rig::PeriodPeakSettings longer;
  longer.test_duration = 20 * 1.12;
  EXPECT_NEAR(rig::period_peaks(synthetic_run(), schedule(), longer).design->n_blocks, 20, 1e-12);
}

TEST(PeriodPeaks, VerdictJudgesTheRuleChosen)
{
  rig::AssessmentCriteria c;
  c.strength.yield_strength = 215e6, c.strength.ultimate_strength = 505e6;
  c.sn.amplitude_1 = 454e6, c.sn.amplitude_2 = 200e6, c.sn.endurance_limit = 200e6;
  c.sn.ultimate_strength = 505e6;
  const rig::RunResult run = synthetic_run();

  c.design_stress                  = rig::DesignStressRule::maximum;
  const rig::RigAssessment maximum = rig::assess_rig(run, schedule(), 0.05, c);
  EXPECT_DOUBLE_EQ(maximum.verdict.peak_von_mises, 23e6);
  EXPECT_DOUBLE_EQ(maximum.verdict.band, 0.05);
  EXPECT_DOUBLE_EQ(maximum.statistical_band, 0);
  ASSERT_TRUE(maximum.peaks);

  c.design_stress              = rig::DesignStressRule::gumbel;
  const rig::RigAssessment g   = rig::assess_rig(run, schedule(), 0.05, c);
  const auto              &d   = *g.peaks->design;
  EXPECT_DOUBLE_EQ(g.verdict.peak_von_mises, d.value);
  EXPECT_NEAR(g.verdict.band, 0.05 + (d.upper - d.value) / d.value, 1e-14);
  EXPECT_GT(g.statistical_band, 0);

  EXPECT_TRUE(g.rule == rig::DesignStressRule::gumbel);

  rig::MotionSchedule two = schedule();
  two.n_periods           = 2;
  EXPECT_THROW(rig::assess_rig(run, two, 0, c), std::invalid_argument);

  // The automatic rule: the Gumbel value from 3 periods on, the largest peak below.
  c.design_stress = rig::DesignStressRule::automatic;
  const rig::RigAssessment automatic = rig::assess_rig(run, schedule(), 0.05, c);
  EXPECT_TRUE(automatic.rule == rig::DesignStressRule::gumbel);
  EXPECT_DOUBLE_EQ(automatic.verdict.peak_von_mises, d.value);
  const rig::RigAssessment short_run = rig::assess_rig(run, two, 0.05, c);
  EXPECT_TRUE(short_run.rule == rig::DesignStressRule::maximum);
  EXPECT_DOUBLE_EQ(short_run.verdict.peak_von_mises, 23e6);
  EXPECT_DOUBLE_EQ(short_run.statistical_band, 0);
}

// The load-cell ratings judge the cells' peak forces at the upper edges of their own bands:
// a side force within the limit fails once its band carries it over, as the stress does.
TEST(RigAssessment, RatingsJudgeTheForceBandsUpperEdges)
{
  rig::AssessmentCriteria c;
  c.strength.yield_strength = 215e6, c.strength.ultimate_strength = 505e6;
  c.sn.amplitude_1 = 454e6, c.sn.amplitude_2 = 200e6, c.sn.endurance_limit = 200e6;
  c.sn.ultimate_strength = 505e6;
  rig::RunResult run = synthetic_run();
  run.peak_axial     = 0.9 * c.cell.rated_capacity;
  run.peak_side      = 0.9 * c.cell.side_load_limit * c.cell.rated_capacity;

  const rig::RigAssessment plain = rig::assess_rig(run, schedule(), 0.05, c);
  EXPECT_TRUE(plain.axial_ok && plain.side_ok && plain.cells_ok);
  EXPECT_EQ(plain.verdict.verdict(), "pass");
  EXPECT_DOUBLE_EQ(plain.judged_side, run.peak_side);

  const rig::RigAssessment banded = rig::assess_rig(run, schedule(), 0.05, c, {0.05, 0.2});
  EXPECT_DOUBLE_EQ(banded.judged_axial, 1.05 * run.peak_axial);
  EXPECT_DOUBLE_EQ(banded.judged_side, 1.2 * run.peak_side);
  EXPECT_TRUE(banded.axial_ok);
  EXPECT_FALSE(banded.side_ok);
  EXPECT_FALSE(banded.cells_ok);
  EXPECT_EQ(banded.verdict.verdict(), "fail");
  EXPECT_TRUE(banded.verdict.stress_ok);
}

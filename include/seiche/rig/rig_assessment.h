// The safety assessment of the rig from a run's figures: the hot-spot stress against yield
// and ultimate with the required factor, judged at the uncertainty band's upper edge
// (assessment::judge_stress), the load cells' ratings (their peak forces at their own bands'
// upper edges), the bolts (simplified VDI 2230) and fatigue (ASTM E1049 rainflow counting,
// Miner's sum on a Basquin S–N line). The judged stress is the run's largest peak, or the
// Gumbel return level of its per-period peaks for the test duration with its confidence
// interval's upper half added to the band (rig/period_peaks.h).
#pragma once

#include <seiche/assessment/bolt_check.h>
#include <seiche/assessment/fatigue_damage.h>
#include <seiche/assessment/safety_verdict.h>
#include <seiche/rig/cell_monitor.h>
#include <seiche/rig/period_peaks.h>
#include <seiche/rig/rig_run.h>

#include <array>
#include <optional>

namespace seiche::rig
{
  /// The load cell's ratings (the manufacturer's data sheet).
  struct CellRating
  {
    double rated_capacity  = 1961.33; ///< N (200 kgf)
    double safe_overload   = 1.5;     ///< fraction of the rated capacity
    double side_load_limit = 0.1;     ///< side load allowed, fraction of the rated capacity
    void   validate() const;
  };

  /// The stress the verdict judges: `maximum`, the largest hot-spot peak after the ramp (one
  /// extreme, which round-off alone moves by several per cent); `gumbel`, the return level of
  /// the per-period peaks for `statistics.test_duration`, its interval the statistical band;
  /// `automatic`, `gumbel` where the run has at least 3 full periods of varying peaks, else
  /// `maximum` (a strictly periodic run, a short one). On the main scene's 5 periods the
  /// Gumbel value moves by 1.6 % (std) under round-off, the maximum by 5.6 %
  /// (benchmarks/coupling/README.md).
  enum class DesignStressRule
  {
    maximum,
    gumbel,
    automatic
  };

  struct AssessmentCriteria
  {
    assessment::StrengthCriteria strength;
    CellRating                   cell;
    assessment::BoltProperties   bolt;
    assessment::SnCurve          sn;
    DesignStressRule             design_stress = DesignStressRule::automatic;
    PeriodPeakSettings           statistics;
  };

  struct RigAssessment
  {
    assessment::SafetyVerdict              verdict; ///< stress, with the checks below added
    bool                                   axial_ok = false, side_ok = false, cells_ok = false;
    /// The cells' peak axial and side forces at their bands' upper edges (N): what the
    /// ratings judge.
    double                                 judged_axial = 0, judged_side = 0;
    std::array<assessment::BoltResult, 4>  bolts{};
    bool                                   bolts_ok = false;
    assessment::FatigueResult              fatigue;
    double                                 damage_per_hour = 0;
    /// The per-period peaks; present when the run has stresses and a full period after the ramp.
    std::optional<PeriodPeaks>             peaks;
    /// The judged stress (Pa) and the relative band added for its statistical interval
    /// ((upper − value)/value; 0 for the maximum rule).
    double                                 design_stress = 0, statistical_band = 0;
    /// The rule applied: `maximum` or `gumbel` (what `automatic` resolved to).
    DesignStressRule                       rule = DesignStressRule::maximum;
  };

  /// The stress a rule judges in a run, with the rule applied and the relative statistical
  /// band of the Gumbel rule ((upper − value)/value; 0 for the maximum).
  struct JudgedStress
  {
    double           value = 0, statistical_band = 0;
    DesignStressRule rule  = DesignStressRule::maximum;
  };

  /// `peaks`: the run's per-period peaks, if it has them. Throws std::invalid_argument for the
  /// Gumbel rule without a design value (fewer than 3 periods, or peaks that do not vary).
  JudgedStress judged_stress(double peak_von_mises, const std::optional<PeriodPeaks> &peaks,
                             DesignStressRule rule);

  /// The same from a run: its per-period peaks computed with `criteria.statistics`.
  JudgedStress judged_stress(const RunResult &run, const MotionSchedule &schedule,
                             const AssessmentCriteria &criteria);

  /// The relative uncertainty bands of the cells' peak axial and side forces.
  struct CellForceBands
  {
    double axial = 0, side = 0;
  };

  /// `band`: the relative uncertainty band of the peak stress from companion runs (0 when none
  /// was computed); `force_bands` those of the cells' forces, which the load-cell ratings
  /// judge at their upper edges as the stress is. The Gumbel rule throws
  /// std::invalid_argument when the run has fewer than 3 full periods or peaks that do not
  /// vary; the automatic rule then judges the maximum.
  RigAssessment assess_rig(const RunResult &run, const MotionSchedule &schedule, double band,
                           const AssessmentCriteria &criteria,
                           const CellForceBands &force_bands = CellForceBands());
} // namespace seiche::rig

#include <seiche/rig/rig_assessment.h>

#include <stdexcept>

namespace seiche::rig
{
  void CellRating::validate() const
  {
    if (!(rated_capacity > 0))
      throw std::invalid_argument("Load cells/Rated capacity: expected a force > 0 N");
    if (!(safe_overload >= 1))
      throw std::invalid_argument("Load cells/Safe overload: expected a fraction >= 1");
    if (!(side_load_limit >= 0))
      throw std::invalid_argument("Load cells/Side load limit: expected a fraction >= 0");
  }

  JudgedStress judged_stress(const double peak_von_mises, const std::optional<PeriodPeaks> &peaks,
                             const DesignStressRule rule)
  {
    JudgedStress j;
    j.value               = peak_von_mises;
    const bool has_design = peaks && peaks->design;
    if (rule == DesignStressRule::gumbel && !has_design)
      throw std::invalid_argument("Assessment/Design stress = gumbel: expected a run with "
                                  "stresses and at least 3 full periods of varying peaks");
    if (rule != DesignStressRule::maximum && has_design)
      {
        const assessment::DesignValue &d = *peaks->design;
        j.rule             = DesignStressRule::gumbel;
        j.value            = d.value;
        j.statistical_band = (d.upper - d.value) / d.value;
      }
    return j;
  }

  namespace
  {
    std::optional<PeriodPeaks> peaks_of(const RunResult &run, const MotionSchedule &schedule,
                                        const AssessmentCriteria &criteria)
    {
      if (run.has_stress && schedule.n_periods >= 1)
        return period_peaks(run, schedule, criteria.statistics);
      return std::nullopt;
    }
  } // namespace

  JudgedStress judged_stress(const RunResult &run, const MotionSchedule &schedule,
                             const AssessmentCriteria &criteria)
  {
    return judged_stress(run.peak_von_mises, peaks_of(run, schedule, criteria), criteria.design_stress);
  }

  RigAssessment assess_rig(const RunResult &run, const MotionSchedule &schedule, const double band,
                           const AssessmentCriteria &criteria, const CellForceBands &force_bands)
  {
    RigAssessment a;
    a.peaks                = peaks_of(run, schedule, criteria);
    const JudgedStress j   = judged_stress(run.peak_von_mises, a.peaks, criteria.design_stress);
    a.rule                 = j.rule;
    a.design_stress        = j.value;
    a.statistical_band     = j.statistical_band;
    a.verdict  = assessment::judge_stress(criteria.strength, a.design_stress, band + a.statistical_band);
    a.judged_axial = run.peak_axial * (1 + force_bands.axial);
    a.judged_side  = run.peak_side * (1 + force_bands.side);
    a.axial_ok     = a.judged_axial <= criteria.cell.rated_capacity;
    a.side_ok      = a.judged_side <= criteria.cell.side_load_limit * criteria.cell.rated_capacity;
    a.cells_ok = a.axial_ok && a.side_ok;

    a.bolts_ok = true;
    for (unsigned i = 0; i < 4; ++i)
      {
        a.bolts[i] = assessment::check_bolt(criteria.bolt, run.bolt_envelope[i]);
        a.bolts_ok = a.bolts_ok && a.bolts[i].ok;
      }

    // Fatigue at the hot spot of the most-stressed cell, over the periodic part of the run.
    a.fatigue = assessment::fatigue_damage(assessment::rainflow_count(run.signed_stress[run.peak_cell]),
                                           criteria.sn);
    a.damage_per_hour =
      run.steady_duration > 0 ? a.fatigue.damage * 3600. / run.steady_duration : 0.;

    a.verdict.add_check("load-cell ratings", a.cells_ok);
    a.verdict.add_check("bolts", a.bolts_ok);
    a.verdict.add_check("fatigue endurance", a.fatigue.endurance_ratio < 1);
    return a;
  }
} // namespace seiche::rig

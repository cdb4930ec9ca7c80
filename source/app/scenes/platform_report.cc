#include "platform_report.h"

#include <seiche/io/markdown_report.h>
#include <seiche/io/summary_json.h>
#include <seiche/sph/fluid_parameters.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

namespace seiche::app::platform_scene
{
  namespace
  {
    using io::format_number;
    using nlohmann::json;

    const char *cell_name(const unsigned i) { return rig::PlatformRig::cell_names[i]; }

    json or_null(const double v, const bool given) { return given ? json(v) : json(nullptr); }

    /// The verdict's figures, the same keys in every scene that judges a stress.
    void add_verdict(json &j, const rig::RigAssessment &a, const bool judged)
    {
      const assessment::SafetyVerdict &v = a.verdict;
      j["utilization"]             = or_null(v.utilization, judged);
      j["utilization_ultimate"]    = or_null(v.utilization_ultimate, judged);
      j["safety_factor"]           = or_null(v.safety_factor, judged);
      j["safety_factor_with_band"] = or_null(v.safety_factor_with_band, judged);
      j["verdict"]                 = judged ? json(v.verdict()) : json(nullptr);
      json checks                  = json::object();
      for (const auto &[name, ok] : v.checks)
        checks[name] = ok;
      checks["stress"]             = judged ? json(v.stress_ok) : json(nullptr);
      j["verdict_checks"]          = checks;
      j["cells_ok"]                = a.cells_ok;
      j["peak_axial_force_judged_N"] = a.judged_axial;
      j["peak_side_force_judged_N"]  = a.judged_side;
      j["bolts_ok"]                = a.bolts_ok;
      j["fatigue_damage_per_hour"] = or_null(a.damage_per_hour, judged);
      j["endurance_ratio"]         = or_null(a.fatigue.endurance_ratio, judged);
    }

    void add_ratings_and_bolts(io::MarkdownReport &report, const rig::RunResult &r,
                               const rig::RigAssessment &a, const rig::AssessmentCriteria &c)
    {
      report.heading(2, "Load-cell ratings");
      report.table({"quantity", "peak", "judged: peak × (1 + its band; 0 without)", "limit", "ok"},
                   {{"axial force", format_number(r.peak_axial) + " N",
                     format_number(a.judged_axial) + " N",
                     format_number(c.cell.rated_capacity) + " N rated (" +
                       format_number(c.cell.safe_overload * c.cell.rated_capacity) + " N safe overload)",
                     a.axial_ok ? "yes" : "no"},
                    {"side force", format_number(r.peak_side) + " N",
                     format_number(a.judged_side) + " N",
                     format_number(c.cell.side_load_limit * c.cell.rated_capacity) + " N",
                     a.side_ok ? "yes" : "no"}});

      report.heading(2, "Bolts (simplified VDI 2230)");
      report.paragraph("One " + c.bolt.size + " " + c.bolt.grade + " bolt per interface, preload " +
                       format_number(c.bolt.preload) + " N, Φ_n = " + format_number(c.bolt.load_factor) +
                       ", μ_G = " + format_number(c.bolt.thread_friction) + ", μ_T = " +
                       format_number(c.bolt.interface_friction) + "; loads: the envelope of each "
                       "cell's tension, side force and bending over the run; bending as an axial "
                       "load 2 M_b / D_A; stripping area ½ π d m_eff (assumptions in "
                       "include/seiche/assessment/bolt_check.h).");
      std::vector<std::vector<std::string>> rows;
      for (unsigned i = 0; i < 4; ++i)
        rows.push_back({cell_name(i), format_number(a.bolts[i].max_bolt_force) + " N",
                        format_number(a.bolts[i].tension_utilization),
                        format_number(a.bolts[i].slip_safety),
                        format_number(a.bolts[i].stripping_safety), a.bolts[i].ok ? "yes" : "no"});
      report.table({"cell", "F_S", "ν (σ_red/R_p0.2)", "S_G slip", "stripping safety", "ok"}, rows);

      report.heading(2, "Fatigue");
      report.paragraph("Rainflow counting (ASTM E1049-85) of the signed hot-spot von Mises stress "
                       "(sign of the axial force) of " + std::string(cell_name(r.peak_cell)) +
                       " over the " + format_number(r.steady_duration) + " s after the ramp: " +
                       format_number(a.fatigue.n_cycles) + " cycles, Goodman mean-stress "
                       "correction, Miner sum against the S–N line (" + c.sn.source +
                       "). Damage per hour " + format_number(a.damage_per_hour) +
                       "; largest amplitude / endurance limit " +
                       format_number(a.fatigue.endurance_ratio) + ".");
    }

    std::string verdict_line(const rig::RigAssessment &a)
    {
      std::string failed;
      for (const auto &[name, ok] : a.verdict.checks)
        if (!ok)
          failed += (failed.empty() ? "" : ", ") + name;
      if (!a.verdict.stress_ok)
        failed = "stress" + std::string(failed.empty() ? "" : ", ") + failed;
      return "Verdict: **" + a.verdict.verdict() + "**" +
             (failed.empty() ? std::string(" (every check passed)") : " (failed: " + failed + ")");
    }

    /// summary.json's `rig_modes`: the rig's lowest modes at rest.
    json rig_modes_json(const std::vector<mbd::Mode> &modes)
    {
      json list = json::array();
      for (const mbd::Mode &m : modes)
        list.push_back({{"frequency_Hz", m.natural_frequency},
                        {"damping_ratio", m.damping_ratio},
                        {"description", m.description}});
      return list;
    }

    /// The report's table of the rig's modes; `model` says which rig was analysed.
    void add_rig_modes(io::MarkdownReport &report, const std::vector<mbd::Mode> &modes,
                       const std::string &model)
    {
      report.heading(2, "Rig modes at rest");
      report.paragraph("Small oscillations of the rig about its static equilibrium at the home "
                       "pose (" + model + "), the legs held by their drivers: natural frequency "
                       "|λ|/2π and damping ratio −Re λ/|λ| of the damped modes of the structure's "
                       "own damping (include/seiche/mbd/modal_analysis.h); the integrator's "
                       "numerical damping is not included. Bodies listed carry ≥ 20 % of the "
                       "largest body's kinetic energy; the motion is the first one's.");
      std::vector<std::vector<std::string>> rows;
      for (std::size_t i = 0; i < modes.size(); ++i)
        rows.push_back({std::to_string(i + 1), format_number(modes[i].natural_frequency) + " Hz",
                        format_number(100 * modes[i].damping_ratio) + " %",
                        modes[i].description});
      report.table({"mode", "frequency", "ζ", "bodies: motion"}, rows);
    }
  } // namespace

  void write_solid_outputs(const SolidStudy &s, const std::filesystem::path &out)
  {
    const rig::RunResult      &r      = s.result;
    const rig::MotionSchedule &motion = s.settings.schedule;
    const bool                 judged = r.has_stress;
    json                       j;
    j["peak_von_mises_Pa"]           = or_null(r.peak_von_mises, judged);
    j["peak_von_mises_with_ramp_Pa"] = or_null(r.peak_von_mises_with_ramp, judged);
    j["peak_cell"]                   = judged ? json(cell_name(r.peak_cell)) : json(nullptr);
    j["peak_time_s"]                 = or_null(r.peak_time, judged);
    j["peak_time_over_T"]            = or_null(motion.over_period(r.peak_time), judged);
    add_verdict(j, s.assessment, judged);
    j["required_safety_factor"]   = s.criteria.strength.required_safety_factor;
    j["yield_strength_Pa"]        = s.criteria.strength.yield_strength;
    j["simulated_time_s"]         = r.simulated_time;
    j["wall_time_s"]              = s.wall_time;
    j["real_time_factor"]         = r.simulated_time / s.wall_time;
    j["cpu_time_s"]               = s.cpu_time;
    j["total_mass_kg"]            = r.supported_mass;
    j["motion_start_s"]           = motion.rest;
    j["period_s"]                 = motion.period;
    j["ramp_periods"]             = motion.ramp_periods;
    j["cell_model"]               = s.superelement ? "superelement" : "rigid";
    j["superelement_source"]      = s.superelement ? json(s.superelement_provenance) : json(nullptr);
    j["stress_model"]             = s.superelement ? "superelement hot spots" :
                                    judged ? "rigid cells, influence factors" : "none";
    j["peak_axial_force_N"]       = r.peak_axial;
    j["peak_axial_force_cell"]    = cell_name(r.peak_axial_cell);
    j["peak_axial_force_time_s"]  = r.peak_axial_time;
    j["peak_side_force_N"]        = r.peak_side;
    j["peak_mean_F1_F3_N"]        = r.peak_mean_f13;
    j["static_axial_force_N"]     = r.static_axial;
    j["time_step_s"]              = s.settings.integrator.time_step;
    j["rho_infinity"]             = s.settings.integrator.rho_infinity;
    j["max_constraint_violation"] = r.max_constraint_violation;
    j["rig_modes"]                = rig_modes_json(s.rig_modes);
    io::write_json(out / "summary.json", j);

    io::MarkdownReport report;
    report.heading(1, "Platform with solid filler");
    report.paragraph("Rig on the 6-DOF platform, cargo a rigid block of " +
                     format_number(s.settings.rig.cargo_density) + " kg/m³ filling " +
                     format_number(s.settings.rig.fill_depth) + " m of the tank; motion " +
                     s.motion_description + " after " + format_number(motion.rest) +
                     " s at rest with a " + format_number(motion.ramp_periods) +
                     "-period C² ramp, T = " + format_number(motion.period) + " s. Load cells: " +
                     (s.superelement ? "flexible (Craig–Bampton superelement, " +
                                         std::to_string(s.n_modes) + " modes, " +
                                         s.superelement_provenance + ")" :
                                       std::string("rigid on bushings") +
                                         (judged ? ", stress from the influence factors" : ", no stresses")) +
                     ". Stress peaks are taken after the ramp (include/seiche/rig/cell_monitor.h).");
    if (judged)
      report.paragraph(verdict_line(s.assessment) + ".");
    std::vector<std::vector<std::string>> rows;
    if (judged)
      {
        const auto &v = s.assessment.verdict;
        rows.push_back({"peak von Mises", format_number(r.peak_von_mises / 1e6) + " MPa (" +
                                            cell_name(r.peak_cell) + ", t/T = " +
                                            format_number(motion.over_period(r.peak_time)) + ")"});
        rows.push_back({"utilisation of yield / ultimate",
                        format_number(v.utilization) + " / " + format_number(v.utilization_ultimate)});
        rows.push_back({"safety factor on yield (required)",
                        format_number(v.safety_factor) + " (" +
                          format_number(s.criteria.strength.required_safety_factor) + ")"});
      }
    rows.push_back({"mass on the cells (jig, tank, cargo)", format_number(r.supported_mass) + " kg"});
    rows.push_back({"peak axial force", format_number(r.peak_axial) + " N (" +
                                          cell_name(r.peak_axial_cell) + ", t/T = " +
                                          format_number(motion.over_period(r.peak_axial_time)) + ")"});
    rows.push_back({"static axial force per cell", format_number(-r.static_axial) + " N"});
    rows.push_back({"simulated / wall time", format_number(r.simulated_time) + " s / " +
                                               format_number(s.wall_time) + " s (" +
                                               format_number(r.simulated_time / s.wall_time) +
                                               "× real time; CPU " + format_number(s.cpu_time) + " s)"});
    rows.push_back({"time step, ρ∞", format_number(s.settings.integrator.time_step) + " s, " +
                                       format_number(s.settings.integrator.rho_infinity)});
    rows.push_back({"max constraint violation", format_number(r.max_constraint_violation) + " m"});
    report.table({"quantity", "value"}, rows);
    if (judged)
      add_ratings_and_bolts(report, r, s.assessment, s.criteria);
    add_rig_modes(report, s.rig_modes, "cargo fixed in the tank");
    report.paragraph("Files: loadcells.csv (axial forces, tension positive, and wrenches on the "
                     "jig), platform.csv (top-plate pose, leg lengths and forces, energy, "
                     "constraint violation), " +
                     std::string(judged ? "hotspots.csv, " : "") +
                     (s.superelement ? "peak_cell.vtu, " : "") + "rig.pvd (bodies over time), summary.json.");
    report.write(out / "report.md");
    std::cout << "peak axial force " << r.peak_axial << " N; "
              << (judged ? "peak von Mises " + format_number(r.peak_von_mises / 1e6) + " MPa, " +
                             s.assessment.verdict.verdict() + "; " :
                           std::string())
              << r.simulated_time / s.wall_time << "x real time" << std::endl;
  }
} // namespace seiche::app::platform_scene

namespace seiche::app::platform_scene
{
  namespace
  {
    /// The per-period peaks of the fluid run and of its solid comparison (rig/period_peaks.h):
    /// the reference study's statistic, the mean of the recurring peaks, compared like with
    /// like; the dynamic parts without the dead load; the extreme; the design stress.
    void add_period_peaks(nlohmann::json &j, io::MarkdownReport &report, const FluidStudy &s)
    {
      using io::format_number;
      using nlohmann::json;
      const rig::RigAssessment &a = s.assessment;
      if (!a.peaks)
        return;
      const rig::PeriodPeaks            &f = *a.peaks;
      const rig::PeriodPeakSettings     &settings = s.criteria.statistics;
      const bool                         filtered = settings.low_pass_cutoff > 0;
      std::optional<rig::PeriodPeaks>    solid;
      if (s.solid && s.solid->has_stress)
        solid = rig::period_peaks(*s.solid, s.settings.rig.schedule, settings);

      const auto add_run = [&](const rig::PeriodPeaks &p, const std::string &run) {
        json by_cell = json::object();
        for (unsigned i = 0; i < 4; ++i)
          by_cell[rig::PlatformRig::cell_names[i]] = p.cell_peaks[i];
        j["period_peaks_" + run + "_Pa"]                      = p.peaks;
        j["period_peaks_by_cell_" + run + "_Pa"]              = by_cell;
        j["period_peak_mean_" + run + "_Pa"]                  = p.moments.mean;
        j["period_peak_std_" + run + "_Pa"]                   = p.moments.std;
        j["period_peaks_low_passed_" + run + "_Pa"]           = filtered ? json(p.peaks_low_passed) : json(nullptr);
        j["period_peak_mean_low_passed_" + run + "_Pa"]       = filtered ? json(p.moments_low_passed.mean) : json(nullptr);
        j["period_peak_std_low_passed_" + run + "_Pa"]        = filtered ? json(p.moments_low_passed.std) : json(nullptr);
        j["static_von_mises_" + run + "_Pa"]                  = p.static_stress;
      };
      add_run(f, "fluid");
      if (solid)
        add_run(*solid, "solid");
      j["n_periods"]           = f.n_periods;
      j["low_pass_cutoff_Hz"]  = settings.low_pass_cutoff;
      j["period_peak_mean_ratio"] = solid ? json(f.moments.mean / solid->moments.mean) : json(nullptr);
      j["period_peak_mean_ratio_low_passed"] =
        solid && filtered ? json(f.moments_low_passed.mean / solid->moments_low_passed.mean) : json(nullptr);
      j["dynamic_part_ratio"]  = solid ? json(f.dynamic_mean() / solid->dynamic_mean()) : json(nullptr);
      j["dynamic_part_ratio_extreme"] =
        solid ? json((f.extreme - f.static_stress) / (solid->extreme - solid->static_stress)) : json(nullptr);
      const auto &d = f.design;
      j["design_stress_rule"] = a.rule == rig::DesignStressRule::gumbel ? "gumbel" : "maximum";
      j["design_stress_rule_requested"] =
        s.criteria.design_stress == rig::DesignStressRule::gumbel  ? "gumbel" :
        s.criteria.design_stress == rig::DesignStressRule::maximum ? "maximum" : "auto";
      j["design_stress_Pa"]          = d ? json(d->value) : json(nullptr);
      j["design_stress_interval_Pa"] = d ? json({d->lower, d->upper}) : json(nullptr);
      j["design_stress_test_periods"] = d ? json(d->n_blocks) : json(nullptr);
      j["design_stress_confidence"]  = settings.confidence;
      j["gumbel_location_Pa"]        = d ? json(d->fit.location) : json(nullptr);
      j["gumbel_scale_Pa"]           = d ? json(d->fit.scale) : json(nullptr);
      j["judged_stress_Pa"]          = a.design_stress;
      j["statistical_band"]          = a.statistical_band;

      const auto mpa = [](const double v) { return format_number(v / 1e6); };
      report.heading(2, "Per-period peaks");
      report.paragraph(
        "The largest hot-spot von Mises over the cells in each of the " + std::to_string(f.n_periods) +
        " periods after the ramp, raw" +
        (filtered ? " and low-passed (zero-phase 2nd-order Butterworth, " +
                      format_number(settings.low_pass_cutoff) + " Hz)" :
                    std::string()) +
        ". Their mean is the reference study's statistic (\"on average the magnitude of peak "
        "stress\": 5.39 MPa solid, 6.50 MPa fluid, ratio 1.21); the dynamic part is the peak "
        "less the stress at rest (dead load " + mpa(f.static_stress) + " MPa here).");
      std::vector<std::vector<std::string>> rows;
      for (unsigned k = 0; k < f.n_periods; ++k)
        rows.push_back({std::to_string(k + 1), mpa(f.peaks[k]),
                        filtered ? mpa(f.peaks_low_passed[k]) : "-",
                        solid ? mpa(solid->peaks[k]) : "-",
                        solid && filtered ? mpa(solid->peaks_low_passed[k]) : "-"});
      report.table({"period", "fluid (MPa)", "fluid, low-passed", "solid (MPa)", "solid, low-passed"}, rows);
      const auto ms = [&](const assessment::SampleMoments &m) { return mpa(m.mean) + " ± " + mpa(m.std); };
      rows = {{"mean ± std of the peaks (MPa)", ms(f.moments), solid ? ms(solid->moments) : "-",
               solid ? format_number(f.moments.mean / solid->moments.mean) : "-"},
              {"low-passed, mean ± std (MPa)", filtered ? ms(f.moments_low_passed) : "-",
               solid && filtered ? ms(solid->moments_low_passed) : "-",
               solid && filtered ? format_number(f.moments_low_passed.mean / solid->moments_low_passed.mean) : "-"},
              {"mean dynamic part (MPa)", mpa(f.dynamic_mean()), solid ? mpa(solid->dynamic_mean()) : "-",
               solid ? format_number(f.dynamic_mean() / solid->dynamic_mean()) : "-"},
              {"extreme (MPa)", mpa(f.extreme), solid ? mpa(solid->extreme) : "-",
               solid ? format_number(f.extreme / solid->extreme) : "-"}};
      report.table({"statistic", "fluid", "solid", "fluid / solid"}, rows);
      if (d)
        report.paragraph(
          "Design stress (Gumbel return level for a test of " + format_number(d->n_blocks) +
          " periods; maximum likelihood, Coles 2001 §3.3): " + mpa(d->value) + " MPa, " +
          format_number(100 * d->confidence) + " % interval " + mpa(d->lower) + "–" + mpa(d->upper) +
          " MPa (delta method; it undercovers for few periods: about 89 % for 20). The verdict "
          "judges " + (a.rule == rig::DesignStressRule::gumbel ?
                         std::string("this design stress, the interval's upper half (") +
                           format_number(100 * a.statistical_band) + " %) added to the band" :
                         std::string("the largest peak (Assessment/Design stress = maximum)")) + ".");
    }

    // The run's Mach number max|v|/c0 (weak compressibility needs it below 0.1).
    void add_mach_number(nlohmann::json &j, const rig::FluidRunResult &fluid,
                         const sph::FluidParameters &p)
    {
      j["max_fluid_speed_m_s"] = fluid.max_fluid_speed;
      j["mach_number"]         = fluid.max_fluid_speed / p.speed_of_sound;
      j["speed_of_sound_m_s"]  = p.speed_of_sound;
    }

    void add_mach_number_warning(io::MarkdownReport &report, const rig::FluidRunResult &fluid,
                                 const sph::FluidParameters &p)
    {
      const std::string mach = sph::mach_number_warning(fluid.max_fluid_speed, p.speed_of_sound);
      if (mach.empty())
        return;
      std::cerr << "Warning: " << mach << std::endl;
      report.paragraph("**Warning:** " + mach + ".");
    }
  } // namespace

  void write_fluid_outputs(const FluidStudy &s, const std::filesystem::path &out)
  {
    using io::format_number;
    using nlohmann::json;
    const rig::FluidRunResult    &fluid  = s.fluid;
    const rig::FluidRunSettings  &c      = s.settings;
    const rig::MotionSchedule    &motion = c.rig.schedule;
    const rig::UncertaintyBand   &band   = s.band;
    const rig::RigAssessment     &a      = s.assessment;
    const std::optional<rig::RunResult> &solid = s.solid;
    const auto   band_part     = [](const double v) { return v >= 0 ? json(v) : json(nullptr); };
    const double over_T        = motion.over_period(fluid.peak_time);
    const char  *cell          = rig::PlatformRig::cell_names[fluid.peak_cell];

    json j;
    j["peak_von_mises_fluid_Pa"] = fluid.peak_von_mises;
    j["peak_von_mises_solid_Pa"] = solid ? json(solid->peak_von_mises) : json(nullptr);
    j["fluid_to_solid_ratio"]    = solid ? json(fluid.peak_von_mises / solid->peak_von_mises) : json(nullptr);
    j["peak_time_over_T"]        = over_T;
    j["peak_time_over_T_solid"]  = solid ? json(motion.over_period(solid->peak_time)) : json(nullptr);
    j["peak_phase"]              = over_T - std::floor(over_T);
    j["peak_von_mises_fluid_with_ramp_Pa"] = fluid.peak_von_mises_with_ramp;
    j["peak_von_mises_solid_with_ramp_Pa"] = solid ? json(solid->peak_von_mises_with_ramp) : json(nullptr);
    j["peak_cell"]               = cell;
    add_verdict(j, a, true);
    j["required_safety_factor"]  = s.criteria.strength.required_safety_factor;
    j["yield_strength_Pa"]       = s.criteria.strength.yield_strength;
    j["coupling_lag_s"]          = c.coupling.lag();
    j["coupling_scheme"] = c.coupling.scheme == coupling::CouplingScheme::iterated ? "iterated" : "explicit";
    j["coupling_max_residual"]   = fluid.max_residual;
    j["coupling_windows"]        = fluid.windows;
    j["coupling_iterations"]     = fluid.iterations;
    j["coupling_unconverged_windows"] = fluid.unconverged;
    j["multibody_time_step_s"]   = c.coupling.multibody_time_step;
    j["exchange_interval_s"]     = c.coupling.exchange_interval;
    j["breadth_m"]               = s.dim == 2 ? json(c.tank.breadth) : json(nullptr);
    j["dimension"]               = s.dim;
    j["particle_spacing_m"]      = c.fluid.particle_spacing;
    j["n_particles"]             = fluid.n_particles;
    j["sph_steps"]               = fluid.sph_steps;
    j["fluid_mass_kg"]           = fluid.fluid_mass;
    // Particles removed from the run (sph::ExcludedParticles), whole-tank mass.
    j["n_excluded_particles"]    = fluid.excluded.count();
    j["n_excluded_penetration"]  = fluid.excluded.penetration;
    j["excluded_mass_kg"]        = fluid.excluded.mass;
    j["excluded_mass_fraction"]  = fluid.excluded.mass / (fluid.excluded.mass + fluid.fluid_mass);
    j["hydrostatic_force_z_N"]   = fluid.hydrostatic.force.z();
    j["static_axial_force_N"]    = fluid.static_axial;
    j["peak_axial_force_N"]      = fluid.peak_axial;
    j["peak_side_force_N"]       = fluid.peak_side;
    j["peak_mean_F1_F3_N"]       = fluid.peak_mean_f13;
    j["peak_mean_F1_F3_solid_N"] = solid ? json(solid->peak_mean_f13) : json(nullptr);
    j["P1_peak_Pa"]              = fluid.peak_p1;
    j["P2_peak_Pa"]              = fluid.peak_p2;
    j["uncertainty_band"]          = band_part(band.band);
    j["uncertainty_band_compares"] = band.computed() ? json(band.description) : json(nullptr);
    j["band_change_spacing"]       = band_part(band.spacing);
    j["band_change_time_step"]     = band_part(band.time_step);
    j["band_change_round_off"]     = band_part(band.round_off);
    j["band_axial_force"]          = band_part(band.axial_force);
    j["band_side_force"]           = band_part(band.side_force);
    j["band_wall_time_s"]          = band.companions_wall_time;
    json runs                      = json::array();
    for (const rig::BandRun &b : band.runs)
      runs.push_back({{"run", b.what}, {"particle_spacing_m", b.spacing},
                      {"multibody_time_step_s", b.time_step}, {"peak_von_mises_Pa", b.peak_von_mises},
                      {"peak_mean_F1_F3_N", b.peak_mean_f13}, {"peak_axial_force_N", b.peak_axial},
                      {"peak_side_force_N", b.peak_side}, {"wall_time_s", b.wall_time},
                      {"judged_stress_Pa", b.judged_stress}});
    j["band_runs"]               = runs;
    j["fluid_wall_time_s"]       = fluid.wall_time;
    j["solid_wall_time_s"]       = solid ? json(solid->wall_time) : json(nullptr);
    j["wall_time_s"]             = s.wall_time;
    j["motion_start_s"]          = motion.rest;
    j["period_s"]                = motion.period;
    j["motion_type"]             = s.motion_type;
    j["motion_description"]      = s.motion_description;
    j["motion_amplitude_m"]      = s.motion_type == "sway" ? json(s.amplitude) : json(nullptr);
    json probe_list = json::array(), gauge_list = json::array();
    for (std::size_t k = 0; k < c.probes.pressure_probes.size(); ++k)
      {
        const sph::TankPoint &p = c.probes.pressure_probes[k];
        probe_list.push_back({{"name", p.name},
                              {"position_m", {p.point.x(), p.point.y(), p.point.z()}},
                              {"peak_Pa", fluid.probe_peaks[k]}});
      }
    for (const sph::TankPoint &g : c.probes.wave_gauges)
      gauge_list.push_back({{"name", g.name}, {"position_m", {g.point.x(), g.point.y(), 0.}}});
    j["pressure_probes"]         = probe_list;
    j["wave_gauges"]             = gauge_list;
    j["stress_model"] = s.superelement ? "superelement hot spots" : "rigid cells, influence factors";
    j["superelement_source"] = s.superelement ? json(s.superelement_provenance) : json(nullptr);
    io::MarkdownReport period_report;
    add_period_peaks(j, period_report, s);
    add_mach_number(j, fluid, c.fluid);
    j["rig_modes"]           = rig_modes_json(s.rig_modes);
    io::write_json(out / "summary.json", j);

    const auto &v = a.verdict;
    io::MarkdownReport report;
    report.heading(1, std::string("Platform with fluid (") + (s.dim == 2 ? "2-D slice" : "3-D") +
                        ") and safety assessment");
    report.paragraph(verdict_line(a) +
                     (band.computed() ? "; uncertainty band ±" + format_number(100 * band.band) +
                                          " % of the peak stress: " + band.description +
                                          "; judged at the band's upper edge, safety factor " +
                                          format_number(v.safety_factor_with_band) :
                                        std::string("; no uncertainty band computed")) +
                     ". The tank of water (fill " + format_number(c.fill_ratio) + ", " +
                     format_number(fluid.fluid_mass) + " kg) " +
                     (s.motion_type == "sway" ? "sways with A = " + format_number(s.amplitude) + " m" :
                                                "moves with the motion " + s.motion_description) +
                     ", T = " + format_number(motion.period) + " s after " + format_number(motion.rest) + " s at rest and a " +
                     format_number(motion.ramp_periods) + "-period C² ramp. Coupling: " +
                     j["coupling_scheme"].get<std::string>() + ", Δt_mbd = " +
                     format_number(c.coupling.multibody_time_step) + " s, window " +
                     format_number(c.coupling.exchange_interval) + " s, lag " +
                     format_number(c.coupling.lag()) + " s; largest window residual " +
                     format_number(fluid.max_residual) + ". Stress peaks are taken after the "
                     "ramp (include/seiche/rig/cell_monitor.h).");
    add_mach_number_warning(report, fluid, c.fluid);
    if (fluid.excluded.count() > 0)
      report.paragraph(std::to_string(fluid.excluded.count()) +
                       " fluid particle(s) were excluded from the run (" +
                       std::to_string(fluid.excluded.density) + " for the density band, " +
                       std::to_string(fluid.excluded.penetration) + " for penetrating a wall, " +
                       std::to_string(fluid.excluded.domain) + " for leaving the domain; " +
                       format_number(fluid.excluded.mass) + " kg; latest at t = " +
                       format_number(fluid.excluded.last_time) + " s: " +
                       fluid.excluded.last_reason + ").");
    report.table(
      {"quantity", "value"},
      {{"peak von Mises, fluid", format_number(fluid.peak_von_mises / 1e6) + " MPa (" + cell +
                                   ", t/T = " + format_number(over_T) + ")"},
       {"peak von Mises, solid filler",
        solid ? format_number(solid->peak_von_mises / 1e6) + " MPa (t/T = " +
                  format_number(motion.over_period(solid->peak_time)) + ")" :
                std::string("not run")},
       {"fluid / solid", solid ? format_number(fluid.peak_von_mises / solid->peak_von_mises) : std::string("-")},
       {"utilisation of yield / ultimate",
        format_number(v.utilization) + " / " + format_number(v.utilization_ultimate)},
       {"safety factor on yield (required)",
        format_number(v.safety_factor) + " (" +
          format_number(s.criteria.strength.required_safety_factor) + ": " + s.criteria.strength.rule + ")"},
       {"uncertainty band", band.computed() ? format_number(band.band) + " (" + band.description + ")" :
                                              std::string("not computed")},
       {"safety factor at the band's upper edge", format_number(v.safety_factor_with_band)},
       {"stress model", j["stress_model"].get<std::string>() +
                          (s.superelement ? " (superelement " + s.superelement_provenance + ")" : std::string())}});
    add_ratings_and_bolts(report, fluid, a, s.criteria);
    if (!band.runs.empty())
      {
        report.heading(2, "Uncertainty band");
        std::vector<std::vector<std::string>> rows;
        for (const rig::BandRun &b : band.runs)
          rows.push_back({b.what, format_number(b.spacing * 1e3) + " mm",
                          format_number(b.time_step * 1e3) + " ms",
                          format_number(b.peak_von_mises / 1e6) + " MPa",
                          format_number(b.judged_stress / 1e6) + " MPa",
                          format_number(b.peak_mean_f13) + " N", format_number(b.peak_axial) + " N",
                          format_number(b.peak_side) + " N", format_number(b.wall_time) + " s"});
        report.table({"run", "Δx", "Δt_mbd", "peak von Mises", "judged stress", "peak mean(F1, F3)",
                      "peak axial force", "peak side force", "wall time"}, rows);
        report.paragraph("Bands of the cells' forces, formed as the stress band: axial " +
                         format_number(100 * std::max(band.axial_force, 0.)) + " %, side " +
                         format_number(100 * std::max(band.side_force, 0.)) + " %.");
      }
    if (!period_report.str().empty())
      report.paragraph(period_report.str());
    add_rig_modes(report, s.rig_modes,
                  "the water as a rigid block of its mass, as in the solid-filler run: its full "
                  "mass moves with the tank, no sloshing and no hydrostatic stiffness");
    report.paragraph("Files: loadcells.csv, hotspots.csv, platform.csv, probes.csv, "
                     "tank_force.csv, coupling.csv (window iterations and residual), "
                     "particles.pvd, rig.pvd, solid/ (the solid-filler comparison), summary.json. "
                     "Wall time " + format_number(s.wall_time) + " s.");
    report.write(out / "report.md");
    std::cout << "peak von Mises fluid " << fluid.peak_von_mises / 1e6 << " MPa"
              << (solid ? ", solid " + format_number(solid->peak_von_mises / 1e6) + " MPa, ratio " +
                            format_number(fluid.peak_von_mises / solid->peak_von_mises) :
                          std::string())
              << ", t/T " << over_T << ": " << v.verdict() << std::endl;
  }
} // namespace seiche::app::platform_scene

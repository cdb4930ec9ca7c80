#include <seiche/io/markdown_report.h>
#include <seiche/rig/uncertainty_band.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seiche::rig
{
  namespace
  {
    std::string number(const double v) { return io::format_number(v); }

    double relative_change(const double peak, const double reference)
    {
      return std::abs(peak - reference) / reference;
    }
  } // namespace

  void BandSettings::validate() const
  {
    if (!(spacing_ratio == 0 || (spacing_ratio > 0 && std::abs(spacing_ratio - 1) > 1e-6)))
      throw std::invalid_argument(
        "Assessment/Band spacing ratio: expected 0 (no companion) or a ratio other than 1");
    if (!(time_step_ratio == 0 || (time_step_ratio > 0 && std::abs(time_step_ratio - 1) > 1e-6)))
      throw std::invalid_argument(
        "Assessment/Band time step ratio: expected 0 (no companion) or a ratio other than 1");
    if (time_step_at_companion && !(spacing_ratio > 0 && time_step_ratio > 0))
      throw std::invalid_argument("Assessment/Band time step spacing: expected 'run' unless both "
                                  "Band spacing ratio and Band time step ratio are given");
  }

  FluidRunSettings band_companion(const FluidRunSettings &run, const BandSettings &band,
                                  const bool spacing, const bool time_step)
  {
    FluidRunSettings v = run;
    if (spacing)
      v.fluid.particle_spacing *= band.spacing_ratio;
    if (time_step)
      {
        v.coupling.multibody_time_step *= band.time_step_ratio;
        v.coupling.exchange_interval *= band.time_step_ratio;
      }
    v.rig.label = "band companion";
    return v;
  }

  FluidRunSettings round_off_companion(const FluidRunSettings &run, const BandSettings &band,
                                       const unsigned int k)
  {
    FluidRunSettings v     = run;
    const double     shift = k * run.fluid.particle_spacing / (band.round_off_runs + 2);
    v.domain = Eigen::AlignedBox3d(run.domain.min() - Eigen::Vector3d::Constant(shift), run.domain.max());
    v.rig.label = "round-off companion " + std::to_string(k);
    return v;
  }

  template <int dim>
  Eigen::AlignedBox3d shared_fluid_domain(const FluidRunSettings &run, const BandSettings &band,
                                          const Eigen::Vector3d &excursion)
  {
    double wall = wall_thickness<dim>(run.tank, run.fluid);
    if (band.spacing_ratio > 0)
      {
        const FluidRunSettings v = band_companion(run, band, true, false);
        wall                     = std::max(wall, wall_thickness<dim>(v.tank, v.fluid));
      }
    return automatic_fluid_domain(run.tank, excursion, 0.1 * run.tank.length + wall);
  }

  template <int dim>
  void validate_band_companions(const FluidRunSettings &run, const BandSettings &band,
                                const std::vector<sph::RigidBodyState> &poses)
  {
    band.validate();
    const auto check = [&](const FluidRunSettings &v, const std::string &entry) {
      try
        {
          validate_fluid_run<dim>(v, poses);
        }
      catch (const std::invalid_argument &e)
        {
          throw std::invalid_argument(entry + ": the companion run is invalid: " + e.what());
        }
    };
    if (band.spacing_ratio > 0)
      check(band_companion(run, band, true, false), "Assessment/Band spacing ratio");
    if (band.time_step_ratio > 0)
      check(band_companion(run, band, band.time_step_at_companion, true),
            "Assessment/Band time step ratio");
    for (unsigned int k = 1; k <= band.round_off_runs; ++k)
      check(round_off_companion(run, band, k), "Assessment/Band round-off runs");
  }

  template <int dim>
  UncertaintyBand compute_uncertainty_band(const FluidRunSettings &run, const BandSettings &band,
                                           const RunResult &this_run, const BandStatistic &statistic)
  {
    UncertaintyBand b;
    if (!band.any())
      return b;
    b.runs.push_back({"this run", run.fluid.particle_spacing, run.coupling.multibody_time_step,
                      this_run.peak_von_mises, this_run.peak_mean_f13, this_run.wall_time,
                      this_run.peak_axial, this_run.peak_side, statistic.of(this_run)});
    const auto companion = [&](const FluidRunSettings &v, const std::string &what) {
      const FluidRunResult r = run_fluid<dim>(v);
      b.runs.push_back({what, v.fluid.particle_spacing, v.coupling.multibody_time_step,
                        r.peak_von_mises, r.peak_mean_f13, r.wall_time, r.peak_axial,
                        r.peak_side, statistic.of(r)});
      b.companions_wall_time += r.wall_time;
      return b.runs.size() - 1;
    };
    // Where each part's runs sit in b.runs: the Δx companion, the Δt_mbd companion and its
    // reference (this run, or the Δx companion), the round-off companions.
    int                      spacing_run = -1, step_run = -1, step_reference = 0;
    std::vector<std::size_t> round_off_runs;
    if (band.spacing_ratio > 0)
      spacing_run = int(companion(band_companion(run, band, true, false), "Δx companion"));
    if (band.time_step_ratio > 0)
      {
        const bool at_companion = band.time_step_at_companion;
        step_run       = int(companion(band_companion(run, band, at_companion, true), "Δt_mbd companion"));
        step_reference = at_companion ? spacing_run : 0;
      }
    for (unsigned int k = 1; k <= band.round_off_runs; ++k)
      round_off_runs.push_back(
        companion(round_off_companion(run, band, k), "round-off companion " + std::to_string(k)));

    // One rule for the judged stress and the cells' forces: each part the relative change of
    // the figure, the round-off part the largest over its companions; −1 where not computed.
    struct Parts
    {
      double spacing = -1, time_step = -1, round_off = -1;
      double sum() const
      {
        return std::max(spacing, 0.) + std::max(time_step, 0.) + std::max(round_off, 0.);
      }
    };
    const auto parts_of = [&](double BandRun::*figure) {
      const auto change = [&](const std::size_t k, const std::size_t reference) {
        return relative_change(b.runs[k].*figure, b.runs[reference].*figure);
      };
      Parts p;
      if (spacing_run >= 0)
        p.spacing = change(spacing_run, 0);
      if (step_run >= 0)
        p.time_step = change(step_run, step_reference);
      if (!round_off_runs.empty())
        p.round_off = 0;
      for (const std::size_t k : round_off_runs)
        p.round_off = std::max(p.round_off, change(k, 0));
      return p;
    };
    const Parts stress = parts_of(&BandRun::judged_stress);
    b.spacing          = stress.spacing;
    b.time_step        = stress.time_step;
    b.round_off        = stress.round_off;
    b.band             = stress.sum();
    b.axial_force      = parts_of(&BandRun::peak_axial).sum();
    b.side_force       = parts_of(&BandRun::peak_side).sum();

    std::vector<std::string> parts;
    if (spacing_run >= 0)
      parts.push_back("Δx " + number(run.fluid.particle_spacing * 1e3) + " vs " +
                      number(b.runs[spacing_run].spacing * 1e3) + " mm: " +
                      number(100 * b.spacing) + " %");
    if (step_run >= 0)
      parts.push_back("Δt_mbd " + number(run.coupling.multibody_time_step * 1e3) + " vs " +
                      number(b.runs[step_run].time_step * 1e3) + " ms at Δx " +
                      number(b.runs[step_run].spacing * 1e3) + " mm: " +
                      number(100 * b.time_step) + " %");
    if (!round_off_runs.empty())
      parts.push_back("largest over " + std::to_string(band.round_off_runs) +
                      " shifted cell grids: " + number(100 * b.round_off) + " %");
    b.description = "change of the " + statistic.name + ", " + parts.front();
    for (std::size_t k = 1; k < parts.size(); ++k)
      b.description += "; " + parts[k];
    b.description += parts.size() > 1 ? " (added)" : "";
    return b;
  }

  template Eigen::AlignedBox3d shared_fluid_domain<2>(const FluidRunSettings &, const BandSettings &,
                                                      const Eigen::Vector3d &);
  template Eigen::AlignedBox3d shared_fluid_domain<3>(const FluidRunSettings &, const BandSettings &,
                                                      const Eigen::Vector3d &);
  template void validate_band_companions<2>(const FluidRunSettings &, const BandSettings &,
                                            const std::vector<sph::RigidBodyState> &);
  template void validate_band_companions<3>(const FluidRunSettings &, const BandSettings &,
                                            const std::vector<sph::RigidBodyState> &);
  template UncertaintyBand compute_uncertainty_band<2>(const FluidRunSettings &, const BandSettings &,
                                                       const RunResult &, const BandStatistic &);
  template UncertaintyBand compute_uncertainty_band<3>(const FluidRunSettings &, const BandSettings &,
                                                       const RunResult &, const BandStatistic &);
} // namespace seiche::rig

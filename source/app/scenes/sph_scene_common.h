// What the fluid-only SPH scenes share: the `Fluid` and `Output` subsections of their .prm,
// their translation into seiche::sph structs, and the time loop that writes probes, particles
// (VTU/PVD), a progress line and the common summary.json figures.
#pragma once

#include <seiche/app/parameter_error.h>
#include <seiche/app/scene.h>
#include <seiche/sph/fluid_parameters.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace seiche::app::sph_scene
{
  /// Subsection `Fluid`: resolution, kernel, equation of state, diffusion, viscosity, time
  /// step and stability guards; the walls, smoothing length and viscosity default to those
  /// of `defaults` (the accurate set or sph::FluidParameters::dbc_set()).
  void declare_fluid_parameters(dealii::ParameterHandler &prm,
                                const sph::FluidParameters &defaults);

  /// Reads `Fluid`; `Speed of sound = auto` gives c0 = coefficient × √(g depth), `auto flow`
  /// c0 = max(coefficient × √(g depth), 10 expected_speed) (Monaghan 1994: c0 ≥ 10 max|v|).
  sph::FluidParameters parse_fluid_parameters(dealii::ParameterHandler &prm, double depth,
                                              double expected_speed);

  /// The fluid speed a sway of amplitude A and period T in a tank of water depth d can drive:
  /// the tank's peak speed A ω plus √(g d), the long-wave celerity, which bounds a sloshing
  /// wave's phase speed √(g tanh(k d)/k), and so its particle speed up to breaking (the
  /// kinematic breaking criterion, u_crest = c_phase).
  double sway_fluid_speed(double amplitude, double period, double depth);

  /// Inside subsection `Probes`: `Pressure probes` and `Wave gauges`, the user's lists of
  /// tank-frame points.
  void declare_probe_lists(dealii::ParameterHandler &prm);
  struct ProbeLists
  {
    std::vector<sph::TankPoint> pressure_probes, wave_gauges;
  };
  /// Their items (y set to 0 in 2-D, a gauge's z to 0); a name must differ from the others of
  /// its list and from the scene's own columns, `probe_columns` and `gauge_columns`.
  ProbeLists parse_probe_lists(dealii::ParameterHandler &prm, int dim,
                               const std::vector<std::string> &probe_columns,
                               const std::vector<std::string> &gauge_columns);

  struct OutputSettings
  {
    double probe_interval    = 1e-3; ///< s, uniform sampling of the probe series
    double particle_interval = 0.05; ///< s between VTU files; 0 for none
  };

  /// Subsection `Output`.
  void           declare_output_parameters(dealii::ParameterHandler &prm);
  OutputSettings parse_output_parameters(dealii::ParameterHandler &prm);

  /// All particles (pressure, density, type 0 fluid / 1 + wall body, velocity) as a VTU.
  template <int dim>
  void write_particles(const sph::WeaklyCompressibleSPH<dim> &sph,
                       const std::filesystem::path           &file);

  struct LoopResult
  {
    double      wall_time_s = 0; ///< time spent in the time loop
    double      cpu_time_s  = 0; ///< CPU time of the process in it, summed over its threads
    bool        completed   = true;
    std::string stop_reason;
    double      stop_time_s = 0;
  };

  /// Advance to t_end, calling `sample(t)` at every multiple of the probe interval (and at
  /// the start) and writing particles to `particles.pvd` + `particles/*.vtu`. A stability
  /// guard ends the loop early with the reason (the outputs written so far stay valid).
  template <int dim>
  LoopResult run_time_loop(sph::WeaklyCompressibleSPH<dim> &sph, double t_end,
                           const OutputSettings &output, const RunContext &context,
                           const std::string &label, const std::function<void(double)> &sample);

  /// The summary.json figures every SPH run has (the keys README.md lists for the SPH scenes).
  template <int dim>
  nlohmann::json common_summary(const sph::WeaklyCompressibleSPH<dim> &sph,
                                const LoopResult &loop);

  /// report.md: what was run, how it ended, and the summary figures as a table.
  void write_report(const RunContext &context, const std::string &title,
                    const std::string &description, const nlohmann::json &summary);

  /// Throws ParameterError(entry, expected, got): `entry` is "Subsection/Entry", `expected` a
  /// phrase ("a positive speed in m/s"). New code calls seiche::app::require.
  [[noreturn]] void bad_parameter(const std::string &entry, const std::string &expected,
                                  const std::string &got);
} // namespace seiche::app::sph_scene

#include <seiche/app/parameter_error.h>
#include <seiche/app/parameter_parsing.h>
#include <seiche/base/physical_constants.h>
#include <seiche/io/markdown_report.h>
#include <seiche/io/point_cloud_vtu.h>
#include <seiche/io/progress_display.h>

#include "sph_scene_common.h"

#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace seiche::app::sph_scene
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::Selection;

  void bad_parameter(const std::string &entry, const std::string &expected,
                     const std::string &got)
  {
    throw ParameterError(entry, expected, got);
  }

  void declare_fluid_parameters(dealii::ParameterHandler &prm,
                                const sph::FluidParameters &defaults)
  {
    const bool dbc = defaults.wall_boundary == sph::WallBoundary::dbc;
    prm.enter_subsection("Fluid");
    prm.declare_entry("Particle spacing", "0.004", Double(),
                      "Initial particle spacing dx (m): the resolution.");
    prm.declare_entry("Smoothing length coefficient",
                      io::format_number(defaults.smoothing_length_coefficient, 6), Double(),
                      "h = coefficient * sqrt(dim) * dx (DualSPHysics coefh).");
    prm.declare_entry("Kernel", "wendland", Selection("wendland|cubic spline"),
                      "Wendland quintic C2 (the paper's) or the cubic spline.");
    prm.declare_entry("Reference density", "1000", Double(), "rho0 (kg/m^3).");
    prm.declare_entry("Speed of sound", "auto", Anything(),
                      "c0 in m/s; `auto` for Speed of sound coefficient * sqrt(g d) with d the "
                      "water depth; `auto flow` for max(that, 10 v) with v the fluid speed the "
                      "scene expects from its motion (c0 >= 10 max|v|, Monaghan 1994), so that "
                      "the Mach number stays below 0.1.");
    prm.declare_entry("Speed of sound coefficient", "10", Double(),
                      "Multiple of sqrt(g d) used when Speed of sound = auto.");
    prm.declare_entry("Density diffusion", "fourtakas", Selection("fourtakas|molteni|none"),
                      "delta-SPH term of the continuity equation: Fourtakas (keeps "
                      "hydrostatics), Molteni-Colagrossi (paper eq. 5) or none.");
    prm.declare_entry("Wall boundary", dbc ? "DBC" : "mDBC", Selection("DBC|mDBC"),
                      "Density of the wall particles: DBC (Crespo et al. 2007, the continuity "
                      "equation; the fluid keeps a gap of about 1.5 h from the walls) or mDBC "
                      "(English et al. 2022: the pressure of a ghost node mirrored into the "
                      "fluid, first-order kernel-corrected, continued into the wall by the body "
                      "force, with the fluid's approach to the wall reflected; the gap closes to "
                      "about dx/2). The accurate set, the 2-D fluid scenes' default: mDBC with "
                      "Smoothing length coefficient 1.2 and Artificial viscosity 0 "
                      "(free-sloshing period within 1 %). The coupled and 3-D scenes default "
                      "to DBC, 1.0 and 0.01 (benchmarks/sph/README.md, The defaults).");
    prm.declare_entry("Delta", "0.1", Double(), "delta of the density diffusion term.");
    prm.declare_entry("Artificial viscosity", io::format_number(defaults.alpha, 6), Double(),
                      "Monaghan's alpha.");
    prm.declare_entry("CFL", "0.2", Double(),
                      "dt = CFL * min(sqrt(h/|a|max), h/(c_max + h nu_max)).");
    prm.declare_entry("Particle shifting", "none", Selection("none|fickian"),
                      "Fickian particle shifting after each corrector (Lind et al. 2012; "
                      "dr = -A h |v| dt grad C, none at the free surface as in DualSPHysics) "
                      "or none.");
    prm.declare_entry("Shifting coefficient", "2", Double(0, 10),
                      "A of the Fickian shifting (DualSPHysics ShiftCoef = -A).");
    prm.declare_entry("Cells per support", "1", Integer(1, 2),
                      "Neighbour cells per kernel support 2h: 1 (3^dim block) or 2 (5^dim).");
    prm.declare_entry("Minimum density ratio", "0.7", Double(),
                      "Stability guard: exclude a fluid particle whose density falls below "
                      "this * rho0.");
    prm.declare_entry("Maximum density ratio", "1.3", Double(),
                      "Stability guard: exclude a fluid particle whose density exceeds this * "
                      "rho0.");
    prm.declare_entry("Minimum time step fraction", "1e-3", Double(),
                      "Stability guard: stop when dt < this * CFL h / c0.");
    prm.declare_entry("Penetration tolerance", "0.5", Double(),
                      "Stability guard: exclude a fluid particle that is this many dx beyond a "
                      "wall's inner face.");
    prm.declare_entry("Maximum excluded fraction", "0.01", Double(),
                      "Fluid particles whose density leaves the band above, that penetrate a "
                      "wall or that leave the domain are excluded from the run and counted "
                      "(DualSPHysics RhopOut, PosOut); stop when the excluded mass exceeds this "
                      "fraction of the fluid mass. 0 stops at the first one.");
    prm.leave_subsection();
  }

  sph::FluidParameters parse_fluid_parameters(dealii::ParameterHandler &prm, const double depth,
                                              const double expected_speed)
  {
    sph::FluidParameters p;
    prm.enter_subsection("Fluid");
    p.particle_spacing             = prm.get_double("Particle spacing");
    p.smoothing_length_coefficient = prm.get_double("Smoothing length coefficient");
    p.kernel = prm.get("Kernel") == "wendland" ? sph::KernelType::wendland :
                                                 sph::KernelType::cubic_spline;
    p.reference_density = prm.get_double("Reference density");
    const std::string c0 = prm.get("Speed of sound");
    const double coefficient = prm.get_double("Speed of sound coefficient");
    if (c0 == "auto" || c0 == "auto flow")
      {
        require(coefficient > 0, "Fluid/Speed of sound coefficient", "a positive multiple");
        p.speed_of_sound = coefficient * std::sqrt(physical_constants::gravity * depth);
        if (c0 == "auto flow")
          p.speed_of_sound = std::max(p.speed_of_sound, 10. * expected_speed);
      }
    else
      {
        const bool is_speed = Double(0).match(c0) && dealii::Utilities::string_to_double(c0) > 0;
        require(is_speed, "Fluid/Speed of sound", "a positive speed in m/s, 'auto' or 'auto flow'");
        p.speed_of_sound = dealii::Utilities::string_to_double(c0);
      }
    const std::string diffusion = prm.get("Density diffusion");
    p.density_diffusion = diffusion == "fourtakas" ? sph::DensityDiffusion::fourtakas :
                          diffusion == "molteni"   ? sph::DensityDiffusion::molteni :
                                                     sph::DensityDiffusion::none;
    p.wall_boundary =
      prm.get("Wall boundary") == "mDBC" ? sph::WallBoundary::mdbc : sph::WallBoundary::dbc;
    p.delta                  = prm.get_double("Delta");
    p.alpha                  = prm.get_double("Artificial viscosity");
    p.cfl                    = prm.get_double("CFL");
    p.particle_shifting      = prm.get("Particle shifting") == "fickian" ?
                                 sph::ParticleShifting::fickian :
                                 sph::ParticleShifting::none;
    p.shifting_coefficient   = prm.get_double("Shifting coefficient");
    p.cells_per_support      = unsigned(prm.get_integer("Cells per support"));
    p.min_density_ratio      = prm.get_double("Minimum density ratio");
    p.max_density_ratio      = prm.get_double("Maximum density ratio");
    p.min_time_step_fraction = prm.get_double("Minimum time step fraction");
    p.penetration_tolerance  = prm.get_double("Penetration tolerance");
    p.max_excluded_fraction  = prm.get_double("Maximum excluded fraction");
    prm.leave_subsection();
    try
      {
        p.validate();
      }
    catch (const std::invalid_argument &e)
      {
        throw ParameterError::problem("Fluid", std::string("subsection Fluid: ") + e.what());
      }
    return p;
  }

  double sway_fluid_speed(const double amplitude, const double period, const double depth)
  {
    return std::abs(amplitude) * 2. * M_PI / period +
           std::sqrt(physical_constants::gravity * depth);
  }

  void declare_probe_lists(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Pressure probes", "", named_values_pattern(3, 3),
                      "More pressure probes, in probes.csv as NAME_Pa after P1 and P2: "
                      "'NAME: x, y, z; ...', tank-frame points (m; origin at the centre of "
                      "the inner bottom face; y unused in 2-D), placed as given (put them "
                      "the DBC gap, Inset h, inside the fluid).");
    prm.declare_entry("Wave gauges", "", named_values_pattern(1, 2),
                      "Wave gauges, in elevation.csv as NAME_m (tank-frame elevation) after "
                      "the scene's own columns: 'NAME: x; ...' or 'NAME: x, y; ...' (3-D), the "
                      "free surface on the vertical line through that tank-frame point.");
  }

  ProbeLists parse_probe_lists(dealii::ParameterHandler &prm, const int dim,
                               const std::vector<std::string> &probe_columns,
                               const std::vector<std::string> &gauge_columns)
  {
    const auto read = [&](const std::string &entry, const unsigned min, const unsigned max,
                          std::vector<std::string> names) {
      std::vector<sph::TankPoint> points;
      for (const auto &[name, v] : get_named_numbers(prm, "Probes/" + entry, min, max))
        {
          require(std::find(names.begin(), names.end(), name) == names.end(), "Probes/" + entry,
                  "a name not used by another column ('" + name + "')");
          names.push_back(name);
          points.push_back({name, max == 3 ? Eigen::Vector3d(v[0], dim == 3 ? v[1] : 0., v[2]) :
                                             Eigen::Vector3d(v[0], v.size() > 1 && dim == 3 ? v[1] : 0., 0.)});
        }
      return points;
    };
    return {read("Pressure probes", 3, 3, probe_columns), read("Wave gauges", 1, 2, gauge_columns)};
  }

  void declare_output_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Probe interval", "0.001", Double(),
                      "Uniform sampling interval of probes.csv, tank_force.csv, ... (s); the "
                      "force rows are eq. 15 averages over each interval.");
    prm.declare_entry("Particle output interval", "0.05", Double(),
                      "Simulated time between particle VTU files (s); 0 writes none.");
    prm.leave_subsection();
  }

  OutputSettings parse_output_parameters(dealii::ParameterHandler &prm)
  {
    OutputSettings o;
    prm.enter_subsection("Output");
    o.probe_interval    = prm.get_double("Probe interval");
    o.particle_interval = prm.get_double("Particle output interval");
    prm.leave_subsection();
    require(o.probe_interval > 0, "Output/Probe interval", "a positive interval in s");
    require(o.particle_interval >= 0, "Output/Particle output interval",
            "an interval ≥ 0 s (0: no particle files)");
    return o;
  }

  template <int dim>
  void write_particles(const sph::WeaklyCompressibleSPH<dim> &sph,
                         const std::filesystem::path &file)
    {
      io::PointCloud cloud;
      io::PointCloud::ScalarField p{"pressure", {}}, rho{"density", {}}, type{"type", {}};
      io::PointCloud::VectorField v{"velocity", {}};
      for (std::size_t i = 0; i < sph.n_particles(); ++i)
        {
          const Eigen::Vector3d x = sph::to_3d<dim>(sph.position(i));
          const Eigen::Vector3d u = sph::to_3d<dim>(sph.velocity(i));
          cloud.positions.push_back(std::array<double, 3>{{x[0], x[1], x[2]}});
          v.values.push_back(std::array<double, 3>{{u[0], u[1], u[2]}});
          p.values.push_back(sph.pressure(i));
          rho.values.push_back(sph.density(i));
          type.values.push_back(sph.is_fluid(i) ? 0. : 1. + sph.body_index(i));
        }
      cloud.scalars = {p, rho, type};
      cloud.vectors = {v};
      io::write_point_cloud_vtu(file, cloud);
    }

  template <int dim>
  LoopResult run_time_loop(sph::WeaklyCompressibleSPH<dim> &sph, const double t_end,
                           const OutputSettings &output, const RunContext &context,
                           const std::string &label, const std::function<void(double)> &sample)
  {
    LoopResult result;
    const std::filesystem::path particle_dir = context.output_directory / "particles";
    std::unique_ptr<io::PvdCollection> pvd;
    if (output.particle_interval > 0)
      {
        std::filesystem::create_directories(particle_dir);
        pvd = std::make_unique<io::PvdCollection>(context.output_directory / "particles.pvd");
      }
    const auto n_samples = static_cast<long>(std::floor(t_end / output.probe_interval + 1e-9));
    const long samples_per_vtu =
      output.particle_interval > 0 ?
        std::max(1L, std::lround(output.particle_interval / output.probe_interval)) :
        0;
    io::ProgressDisplay progress(label, sph.time(), t_end);
    // Wall and CPU time of the loop; the CPU time is the process's (getrusage), all threads.
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never,
                              dealii::TimerOutput::cpu_and_wall_times);
    timer.enter_subsection("time loop");
    try
      {
        long        vtu_count             = 0;
        std::size_t next_exclusion_report = 1;
        for (long k = 0; k <= n_samples; ++k)
          {
            const double t = k * output.probe_interval;
            if (t > sph.time())
              sph.advance_to(t);
            sample(t);
            if (samples_per_vtu > 0 && k % samples_per_vtu == 0)
              {
                std::ostringstream name;
                name << "particles_" << std::setw(5) << std::setfill('0') << vtu_count++ << ".vtu";
                write_particles(sph, particle_dir / name.str());
                pvd->add(t, particle_dir / name.str());
              }
            const std::size_t excluded = sph.excluded_particles().count();
            if (excluded >= next_exclusion_report)
              {
                // A log line at 1, 2, 4, 8, ... excluded particles.
                const auto &ex = sph.excluded_particles();
                std::cerr << "\nt = " << ex.last_time << " s: " << excluded
                          << " fluid particle(s) excluded so far (" << ex.density
                          << " density, " << ex.penetration << " wall, " << ex.domain
                          << " domain; "
                          << 100. * ex.mass / (ex.mass + sph.total_fluid_mass())
                          << " % of the fluid mass); latest: " << ex.last_reason << std::endl;
                while (next_exclusion_report <= excluded)
                  next_exclusion_report *= 2;
              }
            progress.update(sph.time(), sph.n_steps(), sph.last_time_step());
          }
      }
    catch (const sph::SimulationStopped &stop)
      {
        result.completed   = false;
        result.stop_reason = stop.reason;
        result.stop_time_s = stop.time;
        std::cerr << "\n" << stop.what() << std::endl;
      }
    timer.leave_subsection("time loop");
    result.wall_time_s =
      timer.get_summary_data(dealii::TimerOutput::total_wall_time).at("time loop");
    result.cpu_time_s = timer.get_summary_data(dealii::TimerOutput::total_cpu_time).at("time loop");
    progress.finish(sph.time(), sph.n_steps());
    return result;
  }

  template <int dim>
  nlohmann::json common_summary(const sph::WeaklyCompressibleSPH<dim> &sph,
                                const LoopResult &loop)
  {
    nlohmann::json j;
    j["dimension"]           = dim;
    j["n_particles"]         = sph.n_particles();
    j["n_fluid_particles"]   = sph.n_fluid_particles();
    j["n_steps"]             = sph.n_steps();
    j["simulated_time_s"]    = sph.time();
    j["wall_time_s"]         = loop.wall_time_s;
    j["cpu_time_s"]          = loop.cpu_time_s;
    j["particle_steps_per_s"] =
      loop.wall_time_s > 0 ? double(sph.n_particles()) * double(sph.n_steps()) / loop.wall_time_s :
                             0.;
    j["threads"]             = omp_get_max_threads();
    j["particle_spacing_m"]  = sph.parameters().particle_spacing;
    j["smoothing_length_m"]  = sph.smoothing_length();
    j["speed_of_sound_m_s"]  = sph.parameters().speed_of_sound;
    j["max_fluid_speed_m_s"] = sph.max_fluid_speed();
    j["mach_number"]         = sph.max_fluid_speed() / sph.parameters().speed_of_sound;
    // Excluded particles (DualSPHysics RhopOut, PosOut) and their share of the fluid mass:
    // fluid_mass_in_run + excluded = initial fluid mass.
    const sph::ExcludedParticles &ex      = sph.excluded_particles();
    const double                  breadth = dim == 2 ? sph.parameters().breadth : 1.;
    j["n_excluded_particles"]             = ex.count();
    j["n_excluded_density"]               = ex.density;
    j["n_excluded_domain"]                = ex.domain;
    j["n_excluded_penetration"]           = ex.penetration;
    j["excluded_mass_kg"]                 = ex.mass * breadth;
    j["excluded_mass_fraction"]           = ex.mass / (ex.mass + sph.total_fluid_mass());
    j["fluid_mass_in_run_kg"]             = sph.total_fluid_mass() * breadth;
    j["status"]              = loop.completed ? "completed" : "stopped";
    if (!loop.completed)
      {
        j["stop_reason"] = loop.stop_reason;
        j["stop_time_s"] = loop.stop_time_s;
      }
    if (dim == 2)
      j["breadth_m"] = sph.parameters().breadth;
    return j;
  }

  void write_report(const RunContext &context, const std::string &title,
                    const std::string &description, const nlohmann::json &summary)
  {
    io::MarkdownReport report;
    report.heading(1, title);
    report.paragraph(description);
    report.paragraph(summary.value("status", "") == "completed" ?
                       "The run completed." :
                       "The run was stopped by a stability guard at t = " +
                         io::format_number(summary.value("stop_time_s", 0.)) +
                         " s: " + summary.value("stop_reason", std::string()) +
                         ". The series written up to then are valid.");
    const std::string mach = sph::mach_number_warning(summary.value("max_fluid_speed_m_s", 0.),
                                                      summary.value("speed_of_sound_m_s", 1.));
    if (!mach.empty())
      {
        std::cerr << "Warning: " << mach << std::endl;
        report.paragraph("**Warning:** " + mach + ".");
      }
    std::vector<std::vector<std::string>> rows;
    for (const auto &[key, value] : summary.items())
      rows.push_back({key, value.is_number() ? io::format_number(value.get<double>(), 6) :
                                               value.dump()});
    report.table({"figure (summary.json)", "value"}, rows);
    report.write(context.output_directory / "report.md");
  }

  template void write_particles<2>(const sph::WeaklyCompressibleSPH<2> &,
                                   const std::filesystem::path &);
  template void write_particles<3>(const sph::WeaklyCompressibleSPH<3> &,
                                   const std::filesystem::path &);
  template LoopResult run_time_loop<2>(sph::WeaklyCompressibleSPH<2> &, double,
                                       const OutputSettings &, const RunContext &,
                                       const std::string &, const std::function<void(double)> &);
  template LoopResult run_time_loop<3>(sph::WeaklyCompressibleSPH<3> &, double,
                                       const OutputSettings &, const RunContext &,
                                       const std::string &, const std::function<void(double)> &);
  template nlohmann::json common_summary<2>(const sph::WeaklyCompressibleSPH<2> &,
                                            const LoopResult &);
  template nlohmann::json common_summary<3>(const sph::WeaklyCompressibleSPH<3> &,
                                            const LoopResult &);
} // namespace seiche::app::sph_scene

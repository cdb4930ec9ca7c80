// Scenes "platform, fluid" (2-D slice of the tank, whole-tank forces) and "platform, fluid
// 3d": the paper's main case (doc/reference_study.md) and the safety assessment. A thin
// driver: the .prm is read into the rig module's structs and checked before any work (the
// motion's reach, the tank inside the fluid domain, every companion of the uncertainty band);
// rig::run_fluid co-simulates the water and the rig, rig::run_solid runs the same rig with the
// solid filler, rig::compute_uncertainty_band runs the companions, rig::assess_rig gives the
// verdict; the files come from the runs' observers and platform_report.cc.
#include "platform_parameters.h"
#include "platform_report.h"
#include "rig_output.h"
#include "sph_scene_common.h"

#include <seiche/app/scenes.h>

#include <deal.II/base/timer.h>

#include <seiche/base/physical_constants.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace seiche::app
{
  namespace
  {
    using platform_scene::require;

    template <int dim>
    class PlatformFluidScene : public Scene
    {
    public:
      void declare_parameters(dealii::ParameterHandler &prm) const override;
      void parse_parameters(dealii::ParameterHandler &prm, const RunContext &context) override;
      void run(const RunContext &context) override;

    private:
      platform_scene::FluidStudy                  study;
      rig::BandSettings                           band;
      bool                                        solid_comparison = true;
      platform_scene::RigOutputSettings           output;
      double                                      particle_interval = 0;
      platform_scene::SuperelementSource          superelement_source;
      std::shared_ptr<const io::SuperelementData> superelement;
    };

    template <int dim>
    void PlatformFluidScene<dim>::declare_parameters(dealii::ParameterHandler &prm) const
    {
      using dealii::Patterns::Anything;
      using dealii::Patterns::Bool;
      using dealii::Patterns::Double;
      using dealii::Patterns::Integer;
      using dealii::Patterns::Selection;
      prm.enter_subsection("Motion");
      platform_scene::declare_platform_motion(prm);
      platform_scene::declare_motion_schedule(prm);
      prm.leave_subsection();

      platform_scene::declare_platform_parameters(prm);
      prm.enter_subsection("Rig");
      platform_scene::declare_rig_structure(prm);
      prm.declare_entry("Fill ratio", "0.75", Double(0, 1), "Water depth / inner height.");
      prm.declare_entry("Wall layers", "0", Integer(0, 10),
                        "Layers of DBC wall particles; 0: enough for the kernel support.");
      prm.leave_subsection();
      platform_scene::declare_load_cell_parameters(prm);
      platform_scene::declare_assessment_criteria(prm);

      prm.enter_subsection("Coupling");
      prm.declare_entry("Scheme", "explicit", Selection("explicit|iterated"),
                        "explicit: the paper's staggered scheme (one window lag); iterated: "
                        "Gauss–Seidel with Aitken relaxation.");
      prm.declare_entry("Multibody time step", "1e-3", Double(0), "Δt_mbd (s).");
      prm.declare_entry("Exchange interval", "1e-3", Double(0),
                        "Window H (s), a whole multiple of the multibody time step.");
      prm.declare_entry("Rho infinity", "0.8", Double(0, 1), "Generalized-α ρ∞.");
      prm.declare_entry("Maximum iterations", "30", Integer(1), "Iterated scheme.");
      prm.declare_entry("Tolerance", "1e-3", Double(0), "Iterated scheme: relative residual.");
      prm.declare_entry("Initial relaxation", "0.5", Double(0, 1), "Aitken's first factor.");
      prm.declare_entry("Settling time", "0.5", Double(0), "Fluid settles before t = 0 (s).");
      prm.declare_entry("Settling average", "0.1", Double(0),
                        "Hydrostatic wrench: eq. 15 average over the last ... s of settling.");
      prm.declare_entry("Fluid domain", "auto", Anything(),
                        "auto, or the world box x0, y0, z0, x1, y1, z1 (m) the particles stay in.");
      prm.leave_subsection();

      prm.enter_subsection("Probes");
      prm.declare_entry("P1 height", "0.5", Double(), "P1 on the +x wall, height (m).");
      prm.declare_entry("P2 distance from wall", "0.05", Double(), "P2 on the top wall (m).");
      prm.declare_entry("Inset", "1.5", Double(), "Probe distance inside the fluid (h).");
      sph_scene::declare_probe_lists(prm);
      prm.leave_subsection();

      // DBC: at 8 mm its judged impact stress lies 4 % below its 4 mm run, mDBC's 12 % above
      // its own, at 0.65× the fluid time (benchmarks/coupling/README.md).
      sph_scene::declare_fluid_parameters(prm, sph::FluidParameters::dbc_set());
      sph_scene::declare_output_parameters(prm);
      prm.enter_subsection("Output");
      prm.declare_entry("Rig VTU interval", "0.05", Double(0), "Rig snapshots every ... s (0: none).");
      prm.leave_subsection();

      prm.enter_subsection("Assessment");
      prm.declare_entry("Solid filler comparison", "true", Bool(),
                        "Run the same rig with the solid filler and compare.");
      prm.declare_entry("Band spacing ratio", "0", Double(0),
                        "Uncertainty band: a companion run at Δx times this ratio (1.5: a "
                        "coarser one); the band holds the change of the peak stress. 0: none.");
      prm.declare_entry("Band time step ratio", "0", Double(0),
                        "Uncertainty band: a companion run at Δt_mbd (and the exchange "
                        "interval) times this ratio (2: doubled). 0: none.");
      prm.declare_entry("Band time step spacing", "run", Selection("run|companion"),
                        "Δx of the Δt_mbd companion and its reference: the run's own (a full-"
                        "cost extra run), or the companion Δx (the Δt_mbd effect measured at "
                        "the cheaper spacing, compared with the Δx companion).");
      prm.declare_entry("Band round-off runs", "0", Integer(0, 20),
                        "Uncertainty band: this many companions at the run's own Δx and Δt_mbd "
                        "with the fluid domain's lower corner moved by fractions of Δx (the "
                        "physics unchanged, only the order of the floating-point sums); the "
                        "largest change of the peak stress, the round-off scatter that the "
                        "impacts amplify, is added to the band. 0: none.");
      platform_scene::declare_design_stress_parameters(prm);
      prm.leave_subsection();
    }

    template <int dim>
    void PlatformFluidScene<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                                   const RunContext         &context)
    {
      platform_scene::FluidStudy s;
      s.dim                    = dim;
      rig::FluidRunSettings &c = s.settings;
      prm.enter_subsection("Motion");
      c.rig.schedule = platform_scene::parse_motion_schedule(prm);
      const platform_scene::PlatformMotionInput motion =
        platform_scene::parse_platform_motion(prm, context, c.rig.schedule, dim == 2);
      prm.leave_subsection();
      c.rig.motion         = motion.motion;
      s.amplitude          = motion.amplitude;
      s.motion_type        = motion.type;
      s.motion_description = motion.description;

      c.rig.rig.platform = platform_scene::parse_platform_parameters(prm);
      prm.enter_subsection("Rig");
      platform_scene::parse_rig_structure(prm, c.rig.rig);
      c.fill_ratio       = prm.get_double("Fill ratio");
      c.tank.wall_layers = unsigned(prm.get_integer("Wall layers"));
      prm.leave_subsection();
      require(c.fill_ratio > 0, "Rig/Fill ratio", "a fill ratio in (0, 1]");
      c.tank.length         = c.rig.rig.tank_inner.x();
      c.tank.breadth        = c.rig.rig.tank_inner.y();
      c.tank.height         = c.rig.rig.tank_inner.z();
      c.rig.rig.fill_depth  = c.depth();
      c.rig.rig.with_cargo  = false;

      const auto cells   = platform_scene::parse_load_cell_parameters(prm, context, c.rig.rig);
      c.rig.stress_model = cells.stress_model;
      if (cells.superelement.empty())
        require(c.rig.stress_model.defined(), "Load cells/Hot-spot stress per axial force",
                "a positive factor (Pa/N) for rigid cells");
      s.criteria = platform_scene::parse_assessment_criteria(prm, cells.rating);

      prm.enter_subsection("Coupling");
      c.coupling.scheme = prm.get("Scheme") == "iterated" ? coupling::CouplingScheme::iterated :
                                                           coupling::CouplingScheme::explicit_staggered;
      c.coupling.multibody_time_step = prm.get_double("Multibody time step");
      c.coupling.exchange_interval   = prm.get_double("Exchange interval");
      c.rig.integrator.rho_infinity  = prm.get_double("Rho infinity");
      c.rig.integrator.time_step     = c.coupling.multibody_time_step;
      c.coupling.max_iterations      = unsigned(prm.get_integer("Maximum iterations"));
      c.coupling.tolerance           = prm.get_double("Tolerance");
      c.coupling.initial_relaxation  = prm.get_double("Initial relaxation");
      c.coupling.settling_time       = prm.get_double("Settling time");
      c.coupling.settling_average    = prm.get_double("Settling average");
      c.coupling.moment_length       = c.tank.length;
      const std::string domain       = prm.get("Fluid domain");
      prm.leave_subsection();

      prm.enter_subsection("Probes");
      c.probes.p1_height = prm.get_double("P1 height");
      c.probes.p2_offset = prm.get_double("P2 distance from wall");
      c.probes.inset     = prm.get_double("Inset");
      const sph_scene::ProbeLists lists = sph_scene::parse_probe_lists(prm, dim, {"P1", "P2"}, {});
      prm.leave_subsection();
      c.probes.pressure_probes = lists.pressure_probes;
      c.probes.wave_gauges     = lists.wave_gauges;

      // The motion must be reachable before anything is sized by it: the fluid domain takes
      // the tank's excursion, the sound speed the fastest flow the motion can drive (the
      // sway's formula for the paper's sway; else the tank's fastest point plus the long-wave
      // celerity).
      const auto offsets = rig::check_motion_reachable(c.rig.rig, *c.rig.motion, c.rig.schedule);
      const rig::TankMotionReach reach =
        rig::tank_motion_reach(offsets, rig::motion_sample_step(c.rig.schedule), c.tank);
      const Eigen::Vector3d excursion =
        motion.type == "sway" ? Eigen::Vector3d(s.amplitude, 0, 0) : reach.excursion;
      const double fluid_speed =
        motion.type == "sway" ?
          sph_scene::sway_fluid_speed(s.amplitude, c.rig.schedule.period, c.depth()) :
          reach.max_speed + std::sqrt(physical_constants::gravity * c.depth());
      c.fluid = sph_scene::parse_fluid_parameters(prm, c.depth(), fluid_speed);
      if (dim == 2)
        c.fluid.breadth = c.tank.breadth;
      const sph_scene::OutputSettings sph_output = sph_scene::parse_output_parameters(prm);
      output.series_interval = sph_output.probe_interval;
      particle_interval      = sph_output.particle_interval;
      prm.enter_subsection("Output");
      output.rig_vtu_interval = prm.get_double("Rig VTU interval");
      prm.leave_subsection();
      require(output.series_interval >= c.coupling.multibody_time_step, "Output/Probe interval",
              "an interval of at least the multibody time step");

      prm.enter_subsection("Assessment");
      solid_comparison            = prm.get_bool("Solid filler comparison");
      band.spacing_ratio          = prm.get_double("Band spacing ratio");
      band.time_step_ratio        = prm.get_double("Band time step ratio");
      band.time_step_at_companion = prm.get("Band time step spacing") == "companion";
      band.round_off_runs         = static_cast<unsigned int>(prm.get_integer("Band round-off runs"));
      platform_scene::parse_design_stress_parameters(prm, c.rig.schedule, s.criteria);
      prm.leave_subsection();
      band.validate();

      // This run and every companion must be valid with the tank inside the fluid domain at
      // every pose before any work is done.
      const auto poses = rig::tank_poses(offsets);
      if (domain == "auto")
        c.domain = rig::shared_fluid_domain<dim>(c, band, excursion);
      else
        {
          const std::vector<double> v = parse_numbers(domain, "Coupling/Fluid domain", 6, 6);
          require(v[3] > v[0] && v[4] > v[1] && v[5] > v[2], "Coupling/Fluid domain",
                  "'auto' or x0, y0, z0, x1, y1, z1 with x1 > x0, y1 > y0, z1 > z0");
          c.domain = Eigen::AlignedBox3d(Eigen::Vector3d(v[0], v[1], v[2]),
                                         Eigen::Vector3d(v[3], v[4], v[5]));
        }
      rig::validate_fluid_run<dim>(c, poses);
      rig::validate_band_companions<dim>(c, band, poses);
      c.rig.label = std::string("platform, fluid ") + (dim == 2 ? "2-D" : "3-D");
      superelement_source = cells.superelement;
      s.superelement      = !superelement_source.empty();
      study               = s;
    }

    template <int dim>
    void PlatformFluidScene<dim>::run(const RunContext &context)
    {
      dealii::Timer timer;
      const auto   &out = context.output_directory;
      auto         &s   = study;
      if (s.superelement)
        {
          superelement                 = superelement_source.get();
          s.settings.rig.rig.superelement = superelement;
          s.superelement_provenance    = superelement_source.provenance();
        }
      // The rig's modes and its structural damping's tuning, with the water frozen.
      rig::RigRunSettings frozen = s.settings.solid_filler();
      rig::tune_rayleigh_damping(frozen.rig, frozen.motion);
      s.settings.rig.rig.structural_damping = frozen.rig.structural_damping;
      s.rig_modes = rig::modal_analysis(frozen.rig, frozen.motion);
      {
        platform_scene::FluidFilesWriter<dim> files(out, output, true, particle_interval,
                                                    s.settings.probes);
        s.fluid = rig::run_fluid<dim>(s.settings, &files);
      }
      const sph::ExcludedParticles &x = s.fluid.excluded;
      if (x.count() > 0)
        std::cout << "  " << x.count() << " fluid particle(s) excluded (" << x.density
                  << " density, " << x.penetration << " wall, " << x.domain << " domain), "
                  << x.mass << " kg; latest at t = " << x.last_time << " s: " << x.last_reason
                  << std::endl;
      if (superelement)
        platform_scene::write_peak_cell(*superelement, s.fluid, out / "peak_cell.vtu");
      if (solid_comparison)
        {
          std::filesystem::create_directories(out / "solid");
          platform_scene::RigFilesWriter files(out / "solid", output, true);
          s.solid = rig::run_solid(s.settings.solid_filler(), &files);
          if (superelement)
            platform_scene::write_peak_cell(*superelement, *s.solid, out / "solid" / "peak_cell.vtu");
        }
      // The band compares the statistic the verdict judges, run by run.
      const rig::MotionSchedule &schedule = s.settings.rig.schedule;
      const rig::BandStatistic   judged{
        rig::judged_stress(s.fluid, schedule, s.criteria).rule == rig::DesignStressRule::gumbel ?
          "Gumbel design stress" : "peak von Mises",
        [&](const rig::RunResult &r) { return rig::judged_stress(r, schedule, s.criteria).value; }};
      s.band       = rig::compute_uncertainty_band<dim>(s.settings, band, s.fluid, judged);
      s.assessment = rig::assess_rig(s.fluid, s.settings.rig.schedule, std::max(s.band.band, 0.), s.criteria,
                                     {std::max(s.band.axial_force, 0.), std::max(s.band.side_force, 0.)});
      timer.stop();
      s.wall_time = timer.wall_time();
      platform_scene::write_fluid_outputs(s, out);
    }
  } // namespace

  std::unique_ptr<Scene> create_platform_fluid_2d_scene()
  {
    return std::make_unique<PlatformFluidScene<2>>();
  }

  std::unique_ptr<Scene> create_platform_fluid_3d_scene()
  {
    return std::make_unique<PlatformFluidScene<3>>();
  }
} // namespace seiche::app

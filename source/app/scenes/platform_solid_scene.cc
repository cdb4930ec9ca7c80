// Scene "platform, solid filler": the rig on the 6-DOF platform with a rigid cargo block of
// water's density fixed in the tank (the paper's "solid" case), swayed after a rest with the
// C² ramp. A thin driver: the .prm is read into the rig module's structs and checked before
// any work, rig::run_solid runs it (the same run as the fluid scene's solid comparison), the
// files come from the run's observer, and rig::assess_rig gives the verdict.
#include "platform_parameters.h"
#include "platform_report.h"
#include "rig_output.h"

#include <seiche/app/scenes.h>

#include <deal.II/base/timer.h>

namespace seiche::app
{
  namespace
  {
    using platform_scene::require;

    class PlatformSolidScene : public Scene
    {
    public:
      void declare_parameters(dealii::ParameterHandler &prm) const override;
      void parse_parameters(dealii::ParameterHandler &prm, const RunContext &context) override;
      void run(const RunContext &context) override;

    private:
      platform_scene::SolidStudy                  study;
      platform_scene::RigOutputSettings           output;
      platform_scene::SuperelementSource          superelement_source;
      std::shared_ptr<const io::SuperelementData> superelement;
    };

    void PlatformSolidScene::declare_parameters(dealii::ParameterHandler &prm) const
    {
      using dealii::Patterns::Double;
      prm.enter_subsection("Motion");
      platform_scene::declare_platform_motion(prm);
      platform_scene::declare_motion_schedule(prm);
      prm.leave_subsection();

      platform_scene::declare_platform_parameters(prm);
      prm.enter_subsection("Rig");
      platform_scene::declare_rig_structure(prm);
      prm.declare_entry("Fill depth", "0.40125", Double(0), "Depth of the solid filler (m).");
      prm.declare_entry("Filler density", "1000", Double(0), "Water's density (kg/m³).");
      prm.leave_subsection();
      platform_scene::declare_load_cell_parameters(prm);
      platform_scene::declare_assessment_criteria(prm);

      prm.enter_subsection("Integrator");
      prm.declare_entry("Time step", "2e-3", Double(0), "Fixed step (s); 1e-3 to compare with coupled runs.");
      prm.declare_entry("Rho infinity", "0.8", Double(0, 1),
                        "Generalized-α spectral radius at infinite frequency (1: no damping).");
      prm.declare_entry("Output interval", "0.005", Double(0), "CSV rows every ... s.");
      prm.declare_entry("VTU interval", "0.05", Double(0), "Rig snapshots every ... s (0: none).");
      prm.leave_subsection();
    }

    void PlatformSolidScene::parse_parameters(dealii::ParameterHandler &prm, const RunContext &context)
    {
      platform_scene::SolidStudy s;
      rig::RigRunSettings       &r = s.settings;
      prm.enter_subsection("Motion");
      r.schedule = platform_scene::parse_motion_schedule(prm);
      const platform_scene::PlatformMotionInput motion =
        platform_scene::parse_platform_motion(prm, context, r.schedule);
      r.motion             = motion.motion;
      s.motion_description = motion.description;
      prm.leave_subsection();

      r.rig.platform = platform_scene::parse_platform_parameters(prm);
      prm.enter_subsection("Rig");
      platform_scene::parse_rig_structure(prm, r.rig);
      r.rig.fill_depth    = prm.get_double("Fill depth");
      r.rig.cargo_density = prm.get_double("Filler density");
      r.rig.with_cargo    = true;
      require(r.rig.fill_depth > 0 && r.rig.fill_depth <= r.rig.tank_inner.z(), "Rig/Fill depth",
              "a depth in (0, inner tank height]");
      prm.leave_subsection();

      const auto cells = platform_scene::parse_load_cell_parameters(prm, context, r.rig);
      r.stress_model   = cells.stress_model;
      s.criteria       = platform_scene::parse_assessment_criteria(prm, cells.rating);

      prm.enter_subsection("Integrator");
      r.integrator.time_step    = prm.get_double("Time step");
      r.integrator.rho_infinity = prm.get_double("Rho infinity");
      output.series_interval    = prm.get_double("Output interval");
      output.rig_vtu_interval   = prm.get_double("VTU interval");
      prm.leave_subsection();
      require(r.integrator.time_step > 0 && r.integrator.time_step <= 0.01 * r.schedule.period,
              "Integrator/Time step", "a step in (0, T/100]");
      require(output.series_interval >= r.integrator.time_step, "Integrator/Output interval",
              "an interval >= the time step");
      r.label = "platform, solid filler";

      // The motion must be readable and reachable before any work is done.
      rig::check_motion_reachable(r.rig, *r.motion, r.schedule);
      superelement_source = cells.superelement;
      s.superelement      = !superelement_source.empty();
      study               = s;
    }

    void PlatformSolidScene::run(const RunContext &context)
    {
      dealii::Timer timer;
      const auto   &out = context.output_directory;
      if (study.superelement)
        {
          superelement                      = superelement_source.get();
          study.settings.rig.superelement   = superelement;
          study.n_modes                     = superelement->n_modes();
          study.superelement_provenance     = superelement_source.provenance();
        }
      rig::tune_rayleigh_damping(study.settings.rig, study.settings.motion);
      study.rig_modes = rig::modal_analysis(study.settings.rig, study.settings.motion);
      {
        platform_scene::RigFilesWriter files(out, output,
                                             superelement || study.settings.stress_model.defined());
        study.result = rig::run_solid(study.settings, &files);
      }
      if (superelement)
        platform_scene::write_peak_cell(*superelement, study.result, out / "peak_cell.vtu");
      study.assessment = rig::assess_rig(study.result, study.settings.schedule, 0., study.criteria);
      timer.stop();
      study.wall_time = timer.wall_time();
      study.cpu_time  = timer.cpu_time();
      platform_scene::write_solid_outputs(study, out);
    }
  } // namespace

  std::unique_ptr<Scene> create_platform_solid_scene()
  {
    return std::make_unique<PlatformSolidScene>();
  }
} // namespace seiche::app

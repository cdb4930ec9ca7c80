// What the platform scenes (solid filler, fluid) share in their .prm: the motion's time line,
// the `Platform`, `Rig`, `Load cells`, `Material`, `Bolts` and `Fatigue` subsections, read
// into the rig module's structs; and the small parsers of their vector-valued entries.
#pragma once

#include <seiche/app/parameter_error.h>
#include <seiche/app/parameter_parsing.h>
#include <seiche/app/scene.h>
#include <seiche/io/superelement_data.h>
#include <seiche/mbd/platform_motion.h>
#include <seiche/reduction/superelement_cache.h>
#include <seiche/rig/platform_rig.h>
#include <seiche/rig/rig_assessment.h>
#include <seiche/rig/rig_run.h>

#include <deal.II/base/parameter_handler.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace seiche::app::platform_scene
{
  /// app::require: a ParameterError naming the entry and what was expected unless ok.
  using app::require;

  /// Inside subsection `Motion`: period, rest, ramp and periods; each scene adds its motion.
  void                declare_motion_schedule(dealii::ParameterHandler &prm);
  rig::MotionSchedule parse_motion_schedule(dealii::ParameterHandler &prm);

  /// The platform's prescribed motion, read from subsection `Motion`.
  struct PlatformMotionInput
  {
    std::shared_ptr<const mbd::PlatformMotion> motion;
    std::string type;        ///< sway, harmonic or table
    std::string description; ///< for the report: the type and its terms or file
    double      amplitude = 0; ///< Type = sway: A (m)
  };
  /// Inside subsection `Motion`: Type (sway, harmonic, table), Amplitude, Harmonic terms and
  /// Table file.
  void declare_platform_motion(dealii::ParameterHandler &prm);
  /// The motion of those entries; `slice_2d`: a 2-D fluid slice, which moves in x, z and
  /// pitch only, so any other motion is refused. A table must cover the schedule's end time.
  PlatformMotionInput parse_platform_motion(dealii::ParameterHandler &prm, const RunContext &context,
                                            const rig::MotionSchedule &schedule, bool slice_2d = false);

  /// Subsection `Platform`: joint circles, home height, leg stroke, masses.
  void                           declare_platform_parameters(dealii::ParameterHandler &prm);
  mbd::StewartPlatformParameters parse_platform_parameters(dealii::ParameterHandler &prm);

  /// Inside subsection `Rig`: the entries both platform scenes have (cell spacing, jig, tank);
  /// each scene adds its own fill entries.
  void declare_rig_structure(dealii::ParameterHandler &prm);
  void parse_rig_structure(dealii::ParameterHandler &prm, rig::RigParameters &rig);

  /// Where the flexible cells' superelement comes from: the named file when it is current
  /// (its input hash equals that of the reduction .prm's inputs), else built from the
  /// reduction .prm into the run's output folder (superelement/superelement.h5). Without a
  /// reduction .prm the named file is taken as it is.
  class SuperelementSource
  {
  public:
    SuperelementSource() = default;
    /// Checks before any work: the reduction .prm is read and checked, the named file (or the
    /// one an earlier run into `output` built) read when it is current.
    SuperelementSource(const std::filesystem::path &file, const std::filesystem::path &reduction_prm,
                       const std::filesystem::path &output);

    bool empty() const { return file.empty() && reduction_prm.empty(); }
    /// The superelement, built now (saying so) when no current file was found.
    std::shared_ptr<const io::SuperelementData> get();
    /// What was done, for the report: "reused FILE" or "built into FILE (inputs of PRM)".
    const std::string &provenance() const { return what; }

  private:
    std::filesystem::path                       file, reduction_prm, build_file;
    std::optional<reduction::SuperelementInputs> inputs;
    std::shared_ptr<const io::SuperelementData> data;
    std::string                                 what;
  };

  /// Subsection `Load cells`: rigid or flexible cells, bushings, the rigid cells' stress
  /// influence factors and the cells' ratings.
  struct LoadCellSettings
  {
    SuperelementSource        superelement; ///< empty for rigid cells
    rig::InfluenceStressModel stress_model;
    rig::CellRating           rating;
  };
  void             declare_load_cell_parameters(dealii::ParameterHandler &prm);
  LoadCellSettings parse_load_cell_parameters(dealii::ParameterHandler &prm,
                                              const RunContext &context, rig::RigParameters &rig);

  /// Subsections `Material`, `Bolts` and `Fatigue`: what the assessment judges against.
  void                    declare_assessment_criteria(dealii::ParameterHandler &prm);
  rig::AssessmentCriteria parse_assessment_criteria(dealii::ParameterHandler &prm,
                                                    const rig::CellRating   &rating);

  /// Inside subsection `Assessment`: the stress the verdict judges (the largest peak or the
  /// Gumbel return level of the per-period peaks) and the per-period statistics' settings;
  /// checked against the schedule (3 full periods for the Gumbel rule, a test longer than one).
  void declare_design_stress_parameters(dealii::ParameterHandler &prm);
  void parse_design_stress_parameters(dealii::ParameterHandler &prm, const rig::MotionSchedule &schedule,
                                      rig::AssessmentCriteria &criteria);
} // namespace seiche::app::platform_scene

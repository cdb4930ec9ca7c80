// summary.json and report.md of the platform scenes, from the rig module's results.
#pragma once

#include <seiche/rig/rig_assessment.h>
#include <seiche/rig/rig_modes.h>
#include <seiche/rig/uncertainty_band.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace seiche::app::platform_scene
{
  /// What the solid-filler scene ran and found.
  struct SolidStudy
  {
    rig::RigRunSettings     settings;
    rig::AssessmentCriteria criteria;
    std::string             motion_description;
    bool                    superelement = false;
    unsigned int            n_modes      = 0;
    std::string             superelement_provenance; ///< reused or built, and where
    rig::RunResult          result;
    rig::RigAssessment      assessment;
    std::vector<mbd::Mode>  rig_modes; ///< the rig's modes at rest (rig::modal_analysis)
    double                  wall_time = 0, cpu_time = 0;
  };

  void write_solid_outputs(const SolidStudy &study, const std::filesystem::path &out);

  /// What the fluid scene ran and found.
  struct FluidStudy
  {
    int                           dim = 2;
    rig::FluidRunSettings         settings;
    double                        amplitude = 0;        ///< Motion/Type = sway: A (m)
    std::string                   motion_type = "sway"; ///< sway, harmonic or table
    std::string                   motion_description;   ///< the type and its terms or file
    rig::AssessmentCriteria       criteria;
    bool                          superelement = false;
    std::string                   superelement_provenance; ///< reused or built, and where
    rig::FluidRunResult           fluid;
    std::optional<rig::RunResult> solid;
    rig::UncertaintyBand          band;
    rig::RigAssessment            assessment;
    std::vector<mbd::Mode>        rig_modes; ///< of the solid-filler rig: the water frozen
    double                        wall_time = 0;
  };

  void write_fluid_outputs(const FluidStudy &study, const std::filesystem::path &out);
} // namespace seiche::app::platform_scene

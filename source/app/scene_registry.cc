#include <seiche/app/scene.h>
#include <seiche/app/scenes.h>

#include <stdexcept>

namespace seiche::app
{
  const std::vector<SceneInfo> &registered_scenes()
  {
    static const std::vector<SceneInfo> scenes = {
      {"load-cell static",
       "linear-elastic FE model of the S-beam load cell (or any gmsh mesh) under load cases, "
       "with mesh-convergence series and a yield-margin report",
       &create_load_cell_static_scene},
      {"load-cell reduction", "Craig-Bampton superelement of the load cell (HDF5) with stress modes, for the multibody model", &create_load_cell_reduction_scene},
      {"sph dam break 2d",
       "2-D WCSPH dam break (Martin and Moyce): surge front against time",
       &create_sph_dam_break_scene},
      {"sph sloshing prescribed 2d",
       "2-D WCSPH slice of the reference tank under a prescribed sway: P1, P2, tank force",
       &create_sph_sloshing_prescribed_2d_scene},
      {"sph sloshing prescribed 3d",
       "3-D WCSPH reference tank under a prescribed sway: P1, P2, tank force",
       &create_sph_sloshing_prescribed_3d_scene},
      {"platform, solid filler",
       "the rig on the 6-DOF platform with a rigid cargo block in the tank: load-cell forces and "
       "(with a superelement) hot-spot stresses under a prescribed motion",
       &create_platform_solid_scene},
      {"platform, fluid",
       "the paper's main case: the rig with the water (2-D SPH slice, whole-tank forces) "
       "co-simulated with the multibody system, compared with the solid filler; safety, cell "
       "ratings, bolts and fatigue assessment",
       &create_platform_fluid_2d_scene},
      {"platform, fluid 3d",
       "as 'platform, fluid' with the 3-D SPH tank",
       &create_platform_fluid_3d_scene},
    };
    return scenes;
  }

  const SceneInfo &find_scene(const std::string &name)
  {
    std::string known;
    for (const auto &info : registered_scenes())
      {
        if (info.name == name)
          return info;
        known += "\n  '" + info.name + "'";
      }
    throw std::runtime_error("unknown scene '" + name + "'; known scenes:" + known);
  }
} // namespace seiche::app

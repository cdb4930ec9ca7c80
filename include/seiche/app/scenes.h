// Factories of the scenes the executable offers; each lives in source/app/scenes/.
#pragma once

#include <seiche/app/scene.h>

namespace seiche::app
{
  std::unique_ptr<Scene> create_load_cell_static_scene();
  std::unique_ptr<Scene> create_load_cell_reduction_scene();
  std::unique_ptr<Scene> create_sph_dam_break_scene();
  std::unique_ptr<Scene> create_sph_sloshing_prescribed_2d_scene();
  std::unique_ptr<Scene> create_sph_sloshing_prescribed_3d_scene();
  std::unique_ptr<Scene> create_platform_solid_scene();
  std::unique_ptr<Scene> create_platform_fluid_2d_scene();
  std::unique_ptr<Scene> create_platform_fluid_3d_scene();
} // namespace seiche::app

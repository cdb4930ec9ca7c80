// Reading a scene's .prm in two passes: the first finds the `Scene` entry, the second
// declares that scene's parameters and parses the file strictly, so that an unknown or
// malformed entry is an error naming the file and the line.
#pragma once

#include <seiche/app/scene.h>

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <string>

namespace seiche::app
{
  /// Declare the entries every .prm has: `Scene` and `Output directory`.
  void declare_common_parameters(dealii::ParameterHandler &prm, const std::string &scene_name,
                                 const std::string &default_output);

  /// The value of the top-level `Scene` entry of a .prm file.
  std::string read_scene_name(const std::filesystem::path &prm_file);

  /// Declare `scene`'s parameters and parse `prm_file` strictly into `prm`.
  void parse_parameter_file(const std::filesystem::path &prm_file, const SceneInfo &info,
                            const Scene &scene, dealii::ParameterHandler &prm);

  /// Print a documented default .prm of a scene.
  void print_default_parameters(const SceneInfo &info, std::ostream &out);
} // namespace seiche::app

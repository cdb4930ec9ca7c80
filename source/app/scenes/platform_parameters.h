// What the platform scenes (solid filler, fluid) share: the `Platform` subsection of the
// Stewart–Gough platform and the small parsers of their vector-valued entries.
#pragma once

#include <seiche/app/parameter_parsing.h>
#include <seiche/app/scene.h>
#include <seiche/mbd/platform_rig.h>
#include <seiche/mbd/stewart_platform.h>

#include <deal.II/base/parameter_handler.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <string>

namespace seiche::app::platform_scene
{
  /// Throws std::invalid_argument "parameter 'entry': expected ..." unless ok.
  void require(bool ok, const std::string &entry, const std::string &expected);

  /// Exactly N comma-separated numbers.
  template <std::size_t N>
  std::array<double, N> parse_array(const std::string &text, const std::string &entry)
  {
    const std::vector<double> v = parse_numbers(text, entry, N, N);
    std::array<double, N>     a{};
    std::copy(v.begin(), v.end(), a.begin());
    return a;
  }

  Eigen::Vector3d parse_eigen3(const std::string &text, const std::string &entry);

  /// Declare subsection `Platform`: joint circles, home height, leg stroke, masses.
  void declare_platform_parameters(dealii::ParameterHandler &prm);

  /// In subsection `Load cells`: the superelement file for `Model = superelement` (resolved
  /// against the .prm's folder; it must exist, and the message says which scene writes it),
  /// empty for rigid cells.
  std::filesystem::path superelement_file(dealii::ParameterHandler &prm, const RunContext &context);

  /// Inside subsection `Rig`: the entries both platform scenes have (cell spacing, jig, tank);
  /// each scene adds its own fill entries.
  void declare_rig_structure(dealii::ParameterHandler &prm);

  /// Inside subsection `Rig`: read those entries into `rig`.
  void parse_rig_structure(dealii::ParameterHandler &prm, mbd::RigParameters &rig);

  /// Read and check subsection `Platform`.
  mbd::StewartPlatformParameters parse_platform_parameters(dealii::ParameterHandler &prm);
} // namespace seiche::app::platform_scene

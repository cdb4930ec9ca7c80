// Point clouds (SPH particles, rigid-body markers) as VTU for ParaView, and PVD collections
// that tie a series of VTU files to their times. deal.II-free interface; the implementation
// uses deal.II's DataOutBase writers (0-d patches).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace seiche::io
{
  struct PointCloud
  {
    std::vector<std::array<double, 3>> positions;

    struct ScalarField
    {
      std::string         name;
      std::vector<double> values;
    };
    struct VectorField
    {
      std::string                        name;
      std::vector<std::array<double, 3>> values;
    };
    std::vector<ScalarField> scalars;
    std::vector<VectorField> vectors;
  };

  /// Write `cloud` as a VTU file (atomically). Field sizes must equal the number of points.
  void write_point_cloud_vtu(const std::filesystem::path &path, const PointCloud &cloud);

  /// A growing .pvd collection; rewritten (atomically) after every add(), so it is readable at
  /// any moment of a run. File names are stored relative to the .pvd's folder.
  class PvdCollection
  {
  public:
    explicit PvdCollection(std::filesystem::path pvd_path);
    void add(double time, const std::filesystem::path &vtu_path);

  private:
    std::filesystem::path                     pvd_path;
    std::vector<std::pair<double, std::string>> records;
  };
} // namespace seiche::io

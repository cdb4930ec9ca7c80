#include <seiche/io/atomic_file.h>
#include <seiche/io/point_cloud_vtu.h>

#include <deal.II/base/data_out_base.h>

#include <stdexcept>

namespace seiche::io
{
  void write_point_cloud_vtu(const std::filesystem::path &path, const PointCloud &cloud)
  {
    using namespace dealii;
    const std::size_t n_points = cloud.positions.size();
    const unsigned    n_data   = cloud.scalars.size() + 3 * cloud.vectors.size();

    std::vector<std::string> names;
    std::vector<std::tuple<unsigned int, unsigned int, std::string,
                           DataComponentInterpretation::DataComponentInterpretation>>
      vector_ranges;
    for (const auto &s : cloud.scalars)
      {
        if (s.values.size() != n_points)
          throw std::logic_error("point field '" + s.name + "' has the wrong size");
        names.push_back(s.name);
      }
    for (const auto &v : cloud.vectors)
      {
        if (v.values.size() != n_points)
          throw std::logic_error("point field '" + v.name + "' has the wrong size");
        vector_ranges.emplace_back(names.size(), names.size() + 2, v.name,
                                   DataComponentInterpretation::component_is_part_of_vector);
        for (unsigned d = 0; d < 3; ++d)
          names.push_back(v.name);
      }

    std::vector<DataOutBase::Patch<0, 3>> patches(n_points);
    for (std::size_t p = 0; p < n_points; ++p)
      {
        auto &patch = patches[p];
        patch.vertices[0] =
          Point<3>(cloud.positions[p][0], cloud.positions[p][1], cloud.positions[p][2]);
        patch.patch_index = p;
        patch.data.reinit(n_data, 1);
        unsigned row = 0;
        for (const auto &s : cloud.scalars)
          patch.data(row++, 0) = s.values[p];
        for (const auto &v : cloud.vectors)
          for (unsigned d = 0; d < 3; ++d)
            patch.data(row++, 0) = v.values[p][d];
      }

    AtomicOutputFile file(path);
    DataOutBase::VtkFlags flags;
    flags.compression_level = DataOutBase::VtkFlags::best_speed;
    DataOutBase::write_vtu(patches, names, vector_ranges, flags, file.stream());
    file.commit();
  }

  PvdCollection::PvdCollection(std::filesystem::path pvd_path_)
    : pvd_path(std::move(pvd_path_))
  {}

  void PvdCollection::add(double time, const std::filesystem::path &vtu_path)
  {
    records.emplace_back(time, std::filesystem::relative(vtu_path, pvd_path.parent_path()).string());
    AtomicOutputFile file(pvd_path);
    dealii::DataOutBase::write_pvd_record(file.stream(), records);
    file.commit();
  }
} // namespace seiche::io

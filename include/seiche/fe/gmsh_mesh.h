// Meshes from gmsh: a parametric .geo is meshed through the gmsh API (first-order elements,
// which is what deal.II 9.4's GridIn::read_msh reads) and the result is read into a deal.II
// triangulation. Physical groups keep their names: boundary ids are the gmsh tags of the
// physical surfaces (lines in 2-D), material ids those of the physical volumes.
#pragma once

#include <deal.II/grid/tria.h>

#include <filesystem>
#include <map>
#include <string>

namespace seiche::fe
{
  struct PhysicalGroups
  {
    std::map<std::string, int> boundaries; ///< name → tag (dimension dim − 1)
    std::map<std::string, int> domains;    ///< name → tag (dimension dim)

    /// The boundary id of a named group; throws listing the known names when absent.
    int boundary_id(const std::string &name) const;
  };

  /// Mesh `geo_file` in `dim` dimensions with gmsh, overriding the .geo's parameters (those
  /// written `If (!Exists(NAME)) NAME = default; EndIf`), and write msh 4.1 to `msh_file`.
  /// Throws with gmsh's message when the geometry cannot be meshed.
  PhysicalGroups mesh_geo_file(const std::filesystem::path &geo_file,
                               const std::filesystem::path &msh_file, int dim,
                               const std::map<std::string, double> &parameters);

  /// The physical groups of an existing .msh file.
  PhysicalGroups read_physical_groups(const std::filesystem::path &msh_file, int dim);

  /// Read a first-order .msh into `triangulation` (which must be empty) and check it: no
  /// inverted or degenerate cells.
  template <int dim>
  void read_gmsh_mesh(const std::filesystem::path &msh_file,
                      dealii::Triangulation<dim> &triangulation);
} // namespace seiche::fe

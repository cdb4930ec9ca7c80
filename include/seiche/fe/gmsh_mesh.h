// Meshes from gmsh: a parametric .geo is meshed through the gmsh API (first-order elements,
// which is what deal.II 9.4's GridIn::read_msh reads) and the result is read into a deal.II
// triangulation. Physical groups keep their names: boundary ids are the gmsh tags of the
// physical surfaces (lines in 2-D), material ids those of the physical volumes.
//
// read_mesh() is the one path from a scene's `Mesh file` to a triangulation; the .msh it writes
// for a .geo goes into the folder the caller gives (the run's output folder, where it is part of
// the results). check_physical_groups() meshes a .geo in gmsh's memory only, so that input
// checks before any work write no file anywhere.
#pragma once

#include <deal.II/grid/tria.h>

#include <filesystem>
#include <map>
#include <string>

namespace seiche::fe
{
  struct MeshSizeField;

  struct PhysicalGroups
  {
    std::map<std::string, int> boundaries; ///< name → tag (dimension dim − 1)
    std::map<std::string, int> domains;    ///< name → tag (dimension dim)

    /// The boundary id of a named group; throws listing the known names when absent.
    int boundary_id(const std::string &name) const;
  };

  /// Mesh `geo_file` in `dim` dimensions with gmsh, overriding the .geo's parameters (those
  /// written `If (!Exists(NAME)) NAME = default; EndIf`), and write msh 4.1 to `msh_file`
  /// (nothing is written when `msh_file` is empty). Throws with gmsh's message when the
  /// geometry cannot be meshed. A `size_field` (fe/mesh_size_field.h) replaces the .geo's own
  /// size fields: it becomes gmsh's background mesh (a list-based post-processing view read by
  /// a PostView field), sizes from points, curvature and the boundary are switched off, and
  /// the element sizes are bounded by the field's smallest and largest values.
  PhysicalGroups mesh_geo_file(const std::filesystem::path &geo_file,
                               const std::filesystem::path &msh_file, int dim,
                               const std::map<std::string, double> &parameters,
                               const MeshSizeField                 *size_field = nullptr);

  /// The physical groups of an existing .msh file.
  PhysicalGroups read_physical_groups(const std::filesystem::path &msh_file, int dim);

  /// Read a first-order .msh into `triangulation` (which must be empty) and check it: no
  /// inverted or degenerate cells.
  template <int dim>
  void read_gmsh_mesh(const std::filesystem::path &msh_file,
                      dealii::Triangulation<dim> &triangulation);

  /// `mesh_file` into `triangulation` (which must be empty): a .geo is meshed with `parameters`
  /// and its .msh written as `msh_folder / msh_name`; a first-order .msh is read as it is
  /// (`parameters` and the folder unused). Returns the physical groups. Throws naming the file
  /// for any other extension, a missing file, or a .geo given without a folder; a
  /// `size_field` (see mesh_geo_file) needs a .geo.
  template <int dim>
  PhysicalGroups read_mesh(const std::filesystem::path         &mesh_file,
                           const std::map<std::string, double> &parameters,
                           const std::filesystem::path         &msh_folder,
                           const std::string                   &msh_name,
                           dealii::Triangulation<dim>          &triangulation,
                           const MeshSizeField                 *size_field = nullptr);

  /// The physical groups of a .geo (meshed with `parameters` in gmsh's memory, so that an
  /// unmeshable geometry is refused too; nothing is written) or of a .msh.
  PhysicalGroups check_physical_groups(const std::filesystem::path         &mesh_file,
                                       int                                  dim,
                                       const std::map<std::string, double> &parameters);
} // namespace seiche::fe

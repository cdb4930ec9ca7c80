#include <seiche/fe/gmsh_mesh.h>
#include <seiche/fe/mesh_size_field.h>

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <gmsh.h>
#include <omp.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace seiche::fe
{
  int PhysicalGroups::boundary_id(const std::string &name) const
  {
    const auto it = boundaries.find(name);
    if (it != boundaries.end())
      return it->second;
    std::string known;
    for (const auto &[n, tag] : boundaries)
      known += (known.empty() ? "" : ", ") + ("'" + n + "'");
    throw std::invalid_argument("the mesh has no physical boundary group '" + name +
                                "' (it has: " + (known.empty() ? "none" : known) + ")");
  }

  namespace
  {
    /// The gmsh API keeps global state: one session per call, always finalised. gmsh also
    /// sets OpenMP's thread count to its option General.NumThreads (1 by default) when it
    /// starts and when it meshes; the session gives the program its count back, or every SPH
    /// run after a mesh (a scene that checks its superelement's inputs) would run on one
    /// thread.
    class GmshSession
    {
    public:
      explicit GmshSession(const std::vector<std::string> &arguments)
        : openmp_threads(omp_get_max_threads())
      {
        std::vector<char *> argv;
        for (const auto &a : arguments)
          argv.push_back(const_cast<char *>(a.c_str()));
        gmsh::initialize(static_cast<int>(argv.size()), argv.data(), false);
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::logger::start();
      }
      ~GmshSession()
      {
        gmsh::logger::stop();
        gmsh::finalize();
        omp_set_num_threads(openmp_threads);
      }
      std::string errors() const
      {
        std::vector<std::string> log;
        gmsh::logger::get(log);
        std::string out;
        for (const auto &line : log)
          if (line.find("Error") != std::string::npos)
            out += "\n  " + line;
        return out;
      }

    private:
      int openmp_threads;
    };

    PhysicalGroups collect_groups(int dim)
    {
      PhysicalGroups                   groups;
      std::vector<std::pair<int, int>> dim_tags;
      gmsh::model::getPhysicalGroups(dim_tags);
      for (const auto &[d, tag] : dim_tags)
        {
          std::string name;
          gmsh::model::getPhysicalName(d, tag, name);
          if (name.empty())
            name = std::to_string(tag);
          if (d == dim - 1)
            groups.boundaries[name] = tag;
          else if (d == dim)
            groups.domains[name] = tag;
        }
      return groups;
    }

    /// Make `field` gmsh's background mesh: a list-based view (independent of the model being
    /// meshed, which gmsh requires of a background view) of scalar simplices, "SS" tetrahedra
    /// or "ST" triangles, each given as its vertices' x, then y, then z coordinates and then
    /// its vertices' sizes; a PostView field interpolates it.
    void set_background_size_field(const MeshSizeField &field)
    {
      const unsigned n = field.dim + 1;
      std::vector<double> data;
      data.reserve(field.simplices.size() * 4 * n);
      for (const auto &s : field.simplices)
        {
          for (unsigned d = 0; d < 3; ++d)
            for (unsigned v = 0; v < n; ++v)
              data.push_back(field.vertices[s[v]][d]);
          for (unsigned v = 0; v < n; ++v)
            data.push_back(field.sizes[s[v]]);
        }
      const int view = gmsh::view::add("seiche size field");
      gmsh::view::addListData(view, field.dim == 3 ? "SS" : "ST",
                              static_cast<int>(field.simplices.size()), data);
      const int background = gmsh::model::mesh::field::add("PostView");
      gmsh::model::mesh::field::setNumber(background, "ViewTag", view);
      gmsh::model::mesh::field::setAsBackgroundMesh(background);
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
      gmsh::option::setNumber("Mesh.MeshSizeMin", field.min_size());
      gmsh::option::setNumber("Mesh.MeshSizeMax", field.max_size());
    }
  } // namespace

  PhysicalGroups mesh_geo_file(const std::filesystem::path &geo_file,
                               const std::filesystem::path &msh_file, int dim,
                               const std::map<std::string, double> &parameters,
                               const MeshSizeField                 *size_field)
  {
    if (size_field && size_field->dim != static_cast<unsigned>(dim))
      throw std::invalid_argument("mesh size field of dimension " + std::to_string(size_field->dim) +
                                  " for a " + std::to_string(dim) + "-D mesh of '" +
                                  geo_file.string() + "'");
    if (!std::filesystem::is_regular_file(geo_file))
      throw std::invalid_argument("geometry file '" + geo_file.string() + "' does not exist");

    std::vector<std::string> arguments = {"seiche"};
    for (const auto &[name, value] : parameters)
      {
        std::ostringstream v;
        v.precision(17);
        v << value;
        arguments.insert(arguments.end(), {"-setnumber", name, v.str()});
      }
    GmshSession session(arguments);
    try
      {
        gmsh::open(geo_file.string());
        if (size_field)
          set_background_size_field(*size_field);
        gmsh::option::setNumber("Mesh.ElementOrder", 1);
        gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
        gmsh::model::mesh::generate(dim);
      }
    catch (...)
      {
        throw std::runtime_error("gmsh cannot mesh '" + geo_file.string() + "':" +
                                 session.errors());
      }
    std::vector<std::size_t> element_tags, node_tags;
    std::vector<int>         element_types;
    std::vector<std::vector<std::size_t>> tags_by_type, nodes_by_type;
    gmsh::model::mesh::getElements(element_types, tags_by_type, nodes_by_type, dim);
    std::size_t n_elements = 0;
    for (const auto &t : tags_by_type)
      n_elements += t.size();
    const std::string errors = session.errors();
    if (n_elements == 0 || !errors.empty())
      throw std::runtime_error("gmsh cannot mesh '" + geo_file.string() + "' in " +
                               std::to_string(dim) + "-D" +
                               (errors.empty() ? ": no elements were generated" : ":" + errors));

    PhysicalGroups groups = collect_groups(dim);
    if (groups.domains.empty())
      throw std::invalid_argument("geometry file '" + geo_file.string() +
                                  "' defines no physical group of dimension " +
                                  std::to_string(dim) + " (the solid)");
    if (!msh_file.empty())
      gmsh::write(msh_file.string());
    return groups;
  }

  PhysicalGroups read_physical_groups(const std::filesystem::path &msh_file, int dim)
  {
    if (!std::filesystem::is_regular_file(msh_file))
      throw std::invalid_argument("mesh file '" + msh_file.string() + "' does not exist");
    GmshSession session({"seiche"});
    try
      {
        gmsh::open(msh_file.string());
      }
    catch (...)
      {
        throw std::runtime_error("gmsh cannot read '" + msh_file.string() + "':" +
                                 session.errors());
      }
    return collect_groups(dim);
  }

  template <int dim>
  void read_gmsh_mesh(const std::filesystem::path &msh_file,
                      dealii::Triangulation<dim> &triangulation)
  {
    std::ifstream in(msh_file);
    if (!in)
      throw std::invalid_argument("mesh file '" + msh_file.string() + "' does not exist");
    dealii::GridIn<dim> grid_in;
    grid_in.attach_triangulation(triangulation);
    try
      {
        grid_in.read_msh(in);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw std::runtime_error("cannot read mesh '" + msh_file.string() +
                                 "' (deal.II reads first-order msh 2.2/4.1 only):\n" +
                                 std::string(e.what()));
      }
    if (triangulation.n_active_cells() == 0)
      throw std::runtime_error("mesh '" + msh_file.string() + "' has no cells of dimension " +
                               std::to_string(dim));

    // A degenerate (flat or inverted) cell would make the stiffness matrix singular or
    // indefinite; reject it with its position.
    const double h_ref = dealii::GridTools::maximal_cell_diameter(triangulation);
    for (const auto &cell : triangulation.active_cell_iterators())
      if (!(cell->measure() > 1e-12 * std::pow(h_ref, dim)))
        {
          std::ostringstream where;
          where << cell->center();
          throw std::runtime_error("mesh '" + msh_file.string() +
                                   "' has a degenerate cell (volume " +
                                   std::to_string(cell->measure()) + ") near (" + where.str() +
                                   ")");
        }
  }

  namespace
  {
    void check_mesh_file(const std::filesystem::path &mesh_file)
    {
      const auto ext = mesh_file.extension().string();
      if (ext != ".geo" && ext != ".msh")
        throw std::invalid_argument("mesh file '" + mesh_file.string() +
                                    "': expected a gmsh .geo or a first-order .msh");
      if (!std::filesystem::is_regular_file(mesh_file))
        throw std::invalid_argument("mesh file '" + mesh_file.string() + "' does not exist");
    }
  } // namespace

  template <int dim>
  PhysicalGroups read_mesh(const std::filesystem::path         &mesh_file,
                           const std::map<std::string, double> &parameters,
                           const std::filesystem::path         &msh_folder,
                           const std::string                   &msh_name,
                           dealii::Triangulation<dim>          &triangulation,
                           const MeshSizeField                 *size_field)
  {
    check_mesh_file(mesh_file);
    if (size_field && mesh_file.extension() != ".geo")
      throw std::invalid_argument("mesh file '" + mesh_file.string() +
                                  "': a mesh size field needs a .geo to remesh");
    std::filesystem::path msh = mesh_file;
    PhysicalGroups        groups;
    if (mesh_file.extension() == ".geo")
      {
        if (msh_folder.empty() || msh_name.empty())
          throw std::invalid_argument("meshing '" + mesh_file.string() +
                                      "' needs a folder and a name for its .msh");
        msh    = msh_folder / msh_name;
        groups = mesh_geo_file(mesh_file, msh, dim, parameters, size_field);
      }
    else
      groups = read_physical_groups(msh, dim);
    read_gmsh_mesh<dim>(msh, triangulation);
    return groups;
  }

  PhysicalGroups check_physical_groups(const std::filesystem::path         &mesh_file,
                                       const int                            dim,
                                       const std::map<std::string, double> &parameters)
  {
    check_mesh_file(mesh_file);
    return mesh_file.extension() == ".geo" ? mesh_geo_file(mesh_file, {}, dim, parameters)
                                           : read_physical_groups(mesh_file, dim);
  }

  template void read_gmsh_mesh<2>(const std::filesystem::path &, dealii::Triangulation<2> &);
  template void read_gmsh_mesh<3>(const std::filesystem::path &, dealii::Triangulation<3> &);
  template PhysicalGroups read_mesh<2>(const std::filesystem::path &,
                                       const std::map<std::string, double> &,
                                       const std::filesystem::path &, const std::string &,
                                       dealii::Triangulation<2> &, const MeshSizeField *);
  template PhysicalGroups read_mesh<3>(const std::filesystem::path &,
                                       const std::map<std::string, double> &,
                                       const std::filesystem::path &, const std::string &,
                                       dealii::Triangulation<3> &, const MeshSizeField *);
} // namespace seiche::fe

// Scene "load-cell static": the S-beam load cell (or any gmsh mesh with physical groups)
// under a set of static load cases, solved on a mesh-convergence series, with a yield-margin
// report. The verdict uses the body's peak von Mises stress (outside the zones next to
// idealised load introductions, whose stress does not converge) raised by the change of the
// peak between the two finest meshes, so that the discretisation error is on the safe side.
//
// The series is uniform (the .geo meshed at each of `Mesh size factors`) or stress focused:
// each next mesh is the .geo remeshed on a size field from the previous solution's stress
// error indicator (fe/stress_error_indicator.h, fe/mesh_size_field.h), refined where the stress
// peaks, until the governing load case's peak changes by less than `Peak tolerance`.
#include <seiche/app/material_parameters.h>
#include <seiche/app/parameter_parsing.h>
#include <seiche/app/scene.h>
#include <seiche/app/scenes.h>
#include <seiche/assessment/safety_verdict.h>
#include <seiche/fe/elasticity_problem.h>
#include <seiche/fe/gmsh_mesh.h>
#include <seiche/fe/mesh_size_field.h>
#include <seiche/fe/stress_error_indicator.h>
#include <seiche/io/atomic_file.h>
#include <seiche/io/markdown_report.h>
#include <seiche/io/summary_json.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>

namespace seiche::app
{
  namespace
  {
    using seiche::io::format_number;
    constexpr unsigned int max_load_cases = 8;

    /// Peak resident memory of the process so far (getrusage: kB on Linux).
    double peak_resident_memory_bytes()
    {
      struct rusage usage;
      getrusage(RUSAGE_SELF, &usage);
      return 1024.0 * static_cast<double>(usage.ru_maxrss);
    }

    struct LoadCaseSettings
    {
      fe::LoadCase load_case;
      double       required_safety_factor = 0; ///< 0: the global one
    };

    enum class Refinement
    {
      uniform,
      stress_focused
    };

    struct Config
    {
      std::filesystem::path         mesh_file;
      unsigned int                  dimension = 3;
      std::map<std::string, double> geometry_parameters;
      double                        mesh_size = 0;
      std::vector<double>           mesh_size_factors;
      Refinement                    refinement = Refinement::uniform;
      double                        peak_tolerance = 0.01;
      unsigned int                  max_refinement_steps = 6;
      double                        max_dofs = 2e6;
      double                        min_size_factor = 0.1;
      double                        refinement_ratio = 0.5;
      double                        initial_size_factor = 3;
      fe::IsotropicElasticMaterial  material;
      fe::ElasticityProblem<3>::Settings fe_settings;
      std::vector<fe::Support>      supports;
      std::vector<LoadCaseSettings> load_cases;
      double                        required_safety_factor = 1.5;
      std::string                   safety_rule;
      bool                          write_vtu = true;
    };

    /// Results of one load case on one mesh.
    struct CaseResult
    {
      fe::StaticSolution solution;
    };

    struct LevelResult
    {
      double                  mesh_size = 0; ///< the bulk (uniform) or largest target size (m)
      double                  smallest_cell = 0, largest_cell = 0; ///< mean edge lengths (m)
      double                  wall_time = 0; ///< meshing to last solve, s
      unsigned int            n_cells = 0;
      dealii::types::global_dof_index n_dofs = 0;
      std::vector<CaseResult> cases;
      std::map<std::string, double> seconds;
      std::vector<unsigned int>     cg_iterations; ///< of every solve, unit motions included
      /// Stress focused: the size field of the next mesh (absent on the last level).
      std::optional<fe::MeshSizeField> next_size_field;
      double                           max_indicator = 0; ///< largest stress error indicator
    };

    class LoadCellStaticScene : public Scene
    {
    public:
      void declare_parameters(dealii::ParameterHandler &prm) const override;
      void parse_parameters(dealii::ParameterHandler &prm, const RunContext &context) override;
      void run(const RunContext &context) override;

    private:
      template <int dim>
      LevelResult solve_level(const RunContext &context, const std::vector<LevelResult> &levels,
                              const fe::MeshSizeField *size_field);
      /// Whether `result`, solved after `levels`, ends the series.
      bool series_finished(const std::vector<LevelResult> &levels, const LevelResult &result) const;
      /// The governing load case of a level before the band: the largest peak times its
      /// required factor (the first of those tied to round-off).
      unsigned governing_case(const LevelResult &result) const;
      /// Stress focused: the reference stress of each load case, the governing case's peak
      /// times its required factor, over the case's own factor (the stress at which the case
      /// would govern): its stress error indicator is measured against it, so that every case
      /// draws refinement in proportion to its margin.
      std::vector<double> reference_stresses(const LevelResult &result) const;
      /// The relative change of the governing case's peak from `previous` to `result`.
      double peak_change(const LevelResult &previous, const LevelResult &result) const;
      void        write_report(const RunContext &context, const std::vector<LevelResult> &levels,
                               double wall_time, double cpu_time) const;
      /// The strength criteria of load case c (its own required factor, or the global one).
      assessment::StrengthCriteria criteria(unsigned int c) const;
      Config config;
      double initial_indicator = 0; ///< stress focused: the first mesh's largest indicator
    };

    void LoadCellStaticScene::declare_parameters(dealii::ParameterHandler &prm) const
    {
      using dealii::Patterns::Anything;
      using dealii::Patterns::Bool;
      using dealii::Patterns::Double;
      using dealii::Patterns::Integer;
      using dealii::Patterns::Selection;
      prm.enter_subsection("Mesh");
      prm.declare_entry("Mesh file", "../meshes/s_beam_loadcell.geo", Anything(),
                        "A gmsh .geo (meshed by Seiche through gmsh, first-order elements) or a "
                        "first-order .msh; relative to this file's folder.");
      prm.declare_entry("Dimension", "3", Integer(2, 3), "2 (plane) or 3.");
      prm.declare_entry("Geometry parameters", "", assignments_pattern(),
                        "Overrides of the .geo's parameters, 'name = value' separated by ','; "
                        "e.g. 'slot_height = 0.004, fillet_radius = 0.002'.");
      prm.declare_entry("Mesh size", "0.002", Double(0),
                        "Bulk element size (m), passed to the .geo as mesh_size (its local "
                        "sizes scale with it). Ignored for a .msh.");
      prm.declare_entry("Mesh size factors", "2, 1.4142, 1", numbers_pattern(1, 8),
                        "Mesh-convergence series: factors on Mesh size, coarse to fine. The "
                        "report uses the last (finest) and the change from the one before as "
                        "its uncertainty band. A single factor gives no band. Uniform "
                        "refinement only.");
      prm.declare_entry("Refinement", "uniform", Selection("uniform|stress focused"),
                        "uniform: the series of 'Mesh size factors'. stress focused (needs a "
                        ".geo): each next mesh is the .geo remeshed on a size field from the "
                        "previous solution's recovery-based (Zienkiewicz-Zhu) stress error "
                        "indicator, refined where the stress peaks and coarsened elsewhere, "
                        "until the governing peak changes by less than 'Peak tolerance'.");
      prm.declare_entry("Peak tolerance", "0.01", Double(0, 1),
                        "Stress focused: the series stops once the governing load case's peak "
                        "von Mises (the verdict's: per cell at the vertices, outside the "
                        "load-introduction zones) changes by less than this fraction from the "
                        "mesh before.");
      prm.declare_entry("Maximum refinement steps", "6", Integer(1, 20),
                        "Stress focused: at most this many remeshings after the first mesh.");
      prm.declare_entry("Maximum DoFs", "2e6", Double(1),
                        "Stress focused: no further remeshing after a mesh with at least this "
                        "many degrees of freedom.");
      prm.declare_entry("Initial size factor", "3", Double(0),
                        "Stress focused: the series starts on the .geo meshed at this factor "
                        "times 'Mesh size'; no later element is larger than that bulk size.");
      prm.declare_entry("Refinement ratio", "0.5", Double(0.1, 0.95),
                        "Stress focused: the factor on the element size per step where the "
                        "error indicator is largest (the indicator's target falls by this "
                        "ratio to the power of the degree each step; 0.7071 would match a "
                        "uniform series with factors √2 apart).");
      prm.declare_entry("Minimum size factor", "0.1", Double(0, 1),
                        "Stress focused: no element is made smaller than this factor times "
                        "'Mesh size'.");
      prm.leave_subsection();

      prm.enter_subsection("Finite elements");
      prm.declare_entry("Degree", "2", Integer(1, 3),
                        "Polynomial degree. Linear tetrahedra lock in bending: use 2 for stress.");
      prm.declare_entry("Plane stress", "false", Bool(), "2-D only: plane stress (else plane strain).");
      prm.declare_entry("Solver", "AMG-CG", Selection("AMG-CG|Cholesky"),
                        "AMG-CG: CG preconditioned with ML aggregation AMG, one solve per "
                        "load case. Cholesky: CHOLMOD's sparse Cholesky factorisation, computed "
                        "once and reused by every load case (more memory). Rigid couplings are "
                        "master-slave constraints in both (benchmarks/fe/README.md).");
      prm.declare_entry("Solver tolerance", "1e-10", Double(0, 1e-2),
                        "Relative residual of the AMG-preconditioned CG solver.");
      prm.declare_entry("Load introduction distance", "0.002", Double(0),
                        "Points closer than this (m) to a clamped or rigidly coupled surface "
                        "form its load-introduction zone: its stress is reported apart and does "
                        "not enter the verdict.");
      prm.declare_entry("Write VTU", "true", Bool(), "Write the finest mesh's fields (VTU/PVD).");
      prm.leave_subsection();

      declare_material_parameters(prm);

      prm.enter_subsection("Supports");
      prm.declare_entry("Clamped surfaces", "bottom_load", names_pattern(),
                        "Physical groups held fixed, separated by ','.");
      prm.declare_entry("Prescribed displacements", "", named_values_pattern(2, 3, false),
                        "'surface: ux, uy, uz' items separated by ';' (m); write 'free' for a "
                        "component left free, e.g. 'symmetry_x: 0, free, free'.");
      prm.leave_subsection();

      for (unsigned int i = 1; i <= max_load_cases; ++i)
        {
          prm.enter_subsection("Load case " + std::to_string(i));
          prm.declare_entry("Name", "", Anything(), "Empty: this load case is not used.");
          prm.declare_entry("Remote load surface", "", Anything(),
                            "Physical group receiving a remote force and moment.");
          prm.declare_entry("Remote force", "0, 0, 0", numbers_pattern(2, 3), "N, world axes.");
          prm.declare_entry("Remote moment", "0, 0, 0", numbers_pattern(2, 3),
                            "N m, about the reference point.");
          prm.declare_entry("Remote coupling", "rigid", Selection("rigid|averaging"),
                            "rigid: the surface moves rigidly (RBE2); averaging: statically "
                            "equivalent distributed traction (RBE3).");
          prm.declare_entry("Remote reference point", "", numbers_pattern(0, 3),
                            "x, y, z (m); empty: the surface's centroid.");
          prm.declare_entry("Tractions", "", named_values_pattern(2, 3),
                            "'surface: tx, ty, tz' items separated by ';' (Pa).");
          prm.declare_entry("Pressures", "", named_values_pattern(1, 1),
                            "'surface: p' items separated by ';' (Pa, positive pushes inwards).");
          prm.declare_entry("Gravity", "0, 0, 0", numbers_pattern(2, 3),
                            "Body-force acceleration (m/s²).");
          prm.declare_entry("Required safety factor", "0", Double(0),
                            "On yield for this case; 0: the global Required safety factor.");
          prm.leave_subsection();
        }

      prm.enter_subsection("Safety");
      prm.declare_entry("Required safety factor", "1.5", Double(0),
                        "Minimum yield strength / peak von Mises stress.");
      prm.declare_entry("Rule", "", Anything(), "The rule or standard the required factor comes from.");
      prm.leave_subsection();
    }

    void LoadCellStaticScene::parse_parameters(dealii::ParameterHandler &prm,
                                               const RunContext         &context)
    {
      prm.enter_subsection("Mesh");
      config.mesh_file = context.resolve(prm.get("Mesh file"));
      if (!std::filesystem::is_regular_file(config.mesh_file))
        throw ParameterError::problem("Mesh/Mesh file", "Mesh/Mesh file: '" +
                                                          config.mesh_file.string() +
                                                          "' does not exist");
      const auto ext = config.mesh_file.extension().string();
      require(ext == ".geo" || ext == ".msh", "Mesh/Mesh file", "a .geo or .msh file");
      config.dimension           = prm.get_integer("Dimension");
      config.geometry_parameters = get_assignments(prm, "Mesh/Geometry parameters");
      config.mesh_size           = prm.get_double("Mesh size");
      require(config.mesh_size > 0, "Mesh/Mesh size", "a positive size in m");
      config.mesh_size_factors = get_numbers(prm, "Mesh/Mesh size factors", 1, 8);
      require(std::all_of(config.mesh_size_factors.begin(), config.mesh_size_factors.end(),
                          [](const double f) { return f > 0; }),
              "Mesh/Mesh size factors", "positive factors");
      config.refinement = prm.get("Refinement") == "stress focused" ? Refinement::stress_focused
                                                                     : Refinement::uniform;
      config.peak_tolerance       = prm.get_double("Peak tolerance");
      config.max_refinement_steps = prm.get_integer("Maximum refinement steps");
      config.max_dofs             = prm.get_double("Maximum DoFs");
      config.refinement_ratio     = prm.get_double("Refinement ratio");
      config.min_size_factor      = prm.get_double("Minimum size factor");
      config.initial_size_factor  = prm.get_double("Initial size factor");
      if (config.refinement == Refinement::stress_focused)
        {
          require(ext == ".geo", "Mesh/Refinement",
                  "'uniform' for a .msh Mesh file ('stress focused' remeshes the geometry: it "
                  "needs a .geo)");
          require(config.peak_tolerance > 0, "Mesh/Peak tolerance", "a positive fraction");
          require(config.initial_size_factor > 0, "Mesh/Initial size factor", "a positive factor");
          require(config.min_size_factor > 0 && config.min_size_factor < config.initial_size_factor,
                  "Mesh/Minimum size factor", "a positive factor below 'Initial size factor'");
        }
      prm.leave_subsection();

      prm.enter_subsection("Finite elements");
      config.fe_settings.degree                     = prm.get_integer("Degree");
      config.fe_settings.plane_stress               = prm.get_bool("Plane stress");
      config.fe_settings.relative_tolerance         = prm.get_double("Solver tolerance");
      config.fe_settings.solver = prm.get("Solver") == "Cholesky" ? fe::LinearSolver::cholesky :
                                                                    fe::LinearSolver::amg_cg;
      config.fe_settings.load_introduction_distance = prm.get_double("Load introduction distance");
      config.write_vtu                              = prm.get_bool("Write VTU");
      prm.leave_subsection();

      config.material = parse_material_parameters(prm);

      prm.enter_subsection("Supports");
      for (const auto &name : get_names(prm, "Supports/Clamped surfaces"))
        config.supports.push_back(fe::Support{name, {{true, true, true}}, {{0, 0, 0}}});
      const std::string displacements = "Supports/Prescribed displacements";
      for (const auto &[name, values] : get_named_values(prm, displacements, 2, 3))
        {
          require(values.size() == config.dimension, displacements,
                  std::to_string(config.dimension) + " components for surface '" + name + "'");
          fe::Support s{name, {{false, false, false}}, {{0, 0, 0}}};
          for (unsigned d = 0; d < values.size(); ++d)
            if (values[d] != "free")
              {
                s.components[d]   = true;
                s.displacement[d] = to_number(values[d], displacements);
              }
          if (config.dimension == 2)
            s.components[2] = true;
          config.supports.push_back(s);
        }
      prm.leave_subsection();

      for (unsigned int i = 1; i <= max_load_cases; ++i)
        {
          const std::string section = "Load case " + std::to_string(i);
          prm.enter_subsection(section);
          LoadCaseSettings lc;
          lc.load_case.name = prm.get("Name");
          if (!lc.load_case.name.empty())
            {
              const std::string surface = dealii::Utilities::trim(prm.get("Remote load surface"));
              if (!surface.empty())
                {
                  fe::RemoteLoad load;
                  load.surface  = surface;
                  load.force    = get_vector3(prm, section + "/Remote force");
                  load.moment   = get_vector3(prm, section + "/Remote moment");
                  load.coupling = prm.get("Remote coupling") == "rigid" ? fe::Coupling::rigid
                                                                        : fe::Coupling::averaging;
                  if (!get_numbers(prm, section + "/Remote reference point", 0, 3).empty())
                    load.reference_point = get_vector3(prm, section + "/Remote reference point");
                  lc.load_case.remote_loads.push_back(load);
                }
              for (const auto &[name, values] : get_named_numbers(prm, section + "/Tractions", 2, 3))
                lc.load_case.tractions.emplace_back(
                  name, std::array<double, 3>{{values[0], values[1], values.size() > 2 ? values[2] : 0.}});
              for (const auto &[name, values] : get_named_numbers(prm, section + "/Pressures", 1, 1))
                lc.load_case.pressures.emplace_back(name, values[0]);
              lc.load_case.gravity       = get_vector3(prm, section + "/Gravity");
              lc.required_safety_factor  = prm.get_double("Required safety factor");
              const bool has_load = !lc.load_case.remote_loads.empty() || !lc.load_case.tractions.empty() ||
                                    !lc.load_case.pressures.empty() ||
                                    std::abs(lc.load_case.gravity[0]) + std::abs(lc.load_case.gravity[1]) +
                                        std::abs(lc.load_case.gravity[2]) > 0;
              if (!has_load)
                throw ParameterError::problem(section + "/Name",
                                              section + " ('" + lc.load_case.name +
                                                "') applies no load: give a remote load, "
                                                "traction, pressure or gravity");
              config.load_cases.push_back(lc);
            }
          prm.leave_subsection();
        }
      if (config.load_cases.empty())
        throw ParameterError::problem("Load case 1/Name",
                                      "no load case: give at least 'Load case 1/Name'");

      prm.enter_subsection("Safety");
      config.required_safety_factor = prm.get_double("Required safety factor");
      config.safety_rule            = prm.get("Rule");
      prm.leave_subsection();
      require(config.required_safety_factor > 0, "Safety/Required safety factor",
              "a positive factor");

      // Check the physical groups now, before any solve: a .geo is meshed coarsely (four
      // times the coarsest level's size) in gmsh's memory only to read its groups.
      auto check_parameters         = config.geometry_parameters;
      check_parameters["mesh_size"] =
        config.mesh_size * 4 *
        (config.refinement == Refinement::uniform ? config.mesh_size_factors.front() : config.initial_size_factor);
      const fe::PhysicalGroups groups =
        fe::check_physical_groups(config.mesh_file, config.dimension, check_parameters);
      auto check = [&](const std::string &surface, const std::string &where) {
        try
          {
            groups.boundary_id(surface);
          }
        catch (const std::invalid_argument &e)
          {
            throw std::invalid_argument(where + ": " + e.what() + " in '" + config.mesh_file.string() + "'");
          }
      };
      for (const auto &s : config.supports)
        check(s.surface, "Supports");
      for (const auto &lc : config.load_cases)
        {
          for (const auto &l : lc.load_case.remote_loads)
            check(l.surface, "load case '" + lc.load_case.name + "'/Remote load surface");
          for (const auto &t : lc.load_case.tractions)
            check(t.first, "load case '" + lc.load_case.name + "'/Tractions");
          for (const auto &p : lc.load_case.pressures)
            check(p.first, "load case '" + lc.load_case.name + "'/Pressures");
        }
    }

    unsigned LoadCellStaticScene::governing_case(const LevelResult &result) const
    {
      unsigned   governing = 0;
      const auto weighted  = [&](const unsigned c) {
        return result.cases[c].solution.peak_body.von_mises * criteria(c).required_safety_factor;
      };
      for (unsigned c = 1; c < result.cases.size(); ++c)
        if (weighted(c) > weighted(governing) * (1 + 1e-9))
          governing = c;
      return governing;
    }

    std::vector<double> LoadCellStaticScene::reference_stresses(const LevelResult &result) const
    {
      const unsigned g = governing_case(result);
      const double   governing =
        result.cases[g].solution.peak_body.von_mises * criteria(g).required_safety_factor;
      std::vector<double> reference;
      for (unsigned c = 0; c < result.cases.size(); ++c)
        reference.push_back(governing / criteria(c).required_safety_factor);
      return reference;
    }

    double LoadCellStaticScene::peak_change(const LevelResult &previous, const LevelResult &result) const
    {
      const unsigned g    = governing_case(result);
      const double   peak = result.cases[g].solution.peak_body.von_mises;
      return peak > 0 ? std::abs(peak - previous.cases[g].solution.peak_body.von_mises) / peak : 0.0;
    }

    bool LoadCellStaticScene::series_finished(const std::vector<LevelResult> &levels,
                                              const LevelResult              &result) const
    {
      if (config.refinement == Refinement::uniform)
        return levels.size() + 1 == config.mesh_size_factors.size();
      return (!levels.empty() && peak_change(levels.back(), result) < config.peak_tolerance) ||
             levels.size() == config.max_refinement_steps ||
             static_cast<double>(result.n_dofs) >= config.max_dofs;
    }

    template <int dim>
    LevelResult LoadCellStaticScene::solve_level(const RunContext               &context,
                                                 const std::vector<LevelResult> &levels,
                                                 const fe::MeshSizeField        *size_field)
    {
      const dealii::Timer level_timer;
      const unsigned      level = levels.size();
      LevelResult         result;
      const double first_size = config.mesh_size * config.initial_size_factor;
      result.mesh_size = config.refinement == Refinement::uniform ?
                           config.mesh_size * config.mesh_size_factors[level] :
                           (size_field ? size_field->max_size() : first_size);

      dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never,
                                dealii::TimerOutput::cpu_and_wall_times);
      auto params         = config.geometry_parameters;
      params["mesh_size"] = result.mesh_size;
      dealii::Triangulation<dim> triangulation;
      fe::PhysicalGroups         groups;
      {
        dealii::TimerOutput::Scope t(timer, "meshing");
        groups = fe::read_mesh<dim>(config.mesh_file, params, context.output_directory,
                                    "mesh_level_" + std::to_string(level) + ".msh", triangulation,
                                    size_field);
      }
      result.n_cells = triangulation.n_active_cells();
      {
        const std::vector<double> h = fe::cell_sizes(triangulation);
        result.smallest_cell        = *std::min_element(h.begin(), h.end());
        result.largest_cell         = *std::max_element(h.begin(), h.end());
      }

      typename fe::ElasticityProblem<dim>::Settings settings;
      settings.solver                     = config.fe_settings.solver;
      settings.degree                     = config.fe_settings.degree;
      settings.plane_stress               = config.fe_settings.plane_stress;
      settings.relative_tolerance         = config.fe_settings.relative_tolerance;
      settings.load_introduction_distance = config.fe_settings.load_introduction_distance;
      fe::ElasticityProblem<dim> problem(triangulation, groups, config.material, settings);

      std::vector<std::string> rigid;
      for (const auto &lc : config.load_cases)
        for (const auto &l : lc.load_case.remote_loads)
          if (l.coupling == fe::Coupling::rigid &&
              std::find(rigid.begin(), rigid.end(), l.surface) == rigid.end())
            rigid.push_back(l.surface);
      problem.setup_system(config.supports, rigid);
      result.n_dofs = problem.get_dof_handler().n_dofs();
      std::cout << "  mesh level " << level << ": size " << result.mesh_size << " m (cells "
                << result.smallest_cell << " to " << result.largest_cell << " m), "
                << result.n_cells << " cells, " << result.n_dofs << " DoFs" << std::endl;
      problem.assemble_system();

      for (unsigned c = 0; c < config.load_cases.size(); ++c)
        {
          const auto &lc = config.load_cases[c].load_case;
          CaseResult  r;
          r.solution = problem.solve(lc);

          std::cout << "    load case '" << lc.name << "': peak von Mises "
                    << r.solution.peak_body.von_mises / 1e6 << " MPa (body), "
                    << r.solution.peak_load_introduction.von_mises / 1e6
                    << " MPa (load introduction), "
                    << r.solution.peak_body_nodal_average.von_mises / 1e6
                    << " MPa (body, nodal average)" << std::endl;
          result.cases.push_back(std::move(r));
        }
      const bool last = series_finished(levels, result);
      if (config.refinement == Refinement::stress_focused && !last)
        {
          // The next mesh: the indicator of every load case against its reference stress, so
          // that each case's peak is resolved in proportion to its margin; the target falls
          // by ratio^p per step from the first mesh's largest value (the hot spots' size
          // shrinks by the ratio).
          dealii::TimerOutput::Scope t(timer, "size field");
          fe::StressErrorIndicator  indicator;
          const std::vector<double> reference = reference_stresses(result);
          for (unsigned c = 0; c < result.cases.size(); ++c)
            if (reference[c] > 0)
              fe::combine_maximum(indicator, fe::stress_error_indicator(problem, result.cases[c].solution.displacement,
                                                                        reference[c]));
          if (indicator.values.empty())
            throw std::runtime_error("Mesh/Refinement: no load case stresses the body, so there is no "
                                     "stress to focus the mesh on");
          const auto largest = std::max_element(indicator.values.begin(), indicator.values.end());
          result.max_indicator = *largest;
          auto largest_cell = triangulation.begin_active();
          std::advance(largest_cell, largest - indicator.values.begin());
          if (level == 0)
            initial_indicator = result.max_indicator;
          fe::SizeFieldSettings s;
          s.degree   = config.fe_settings.degree;
          s.target   = initial_indicator * std::pow(config.refinement_ratio, s.degree * (level + 1.0));
          s.min_size = config.mesh_size * config.min_size_factor;
          s.max_size = first_size;
          result.next_size_field = fe::stress_focused_size_field(triangulation, indicator, s);
          std::cout << "    stress error indicator: largest " << result.max_indicator << " (at "
                    << largest_cell->center() << "), target "
                    << s.target << "; next sizes " << result.next_size_field->min_size() << " to "
                    << result.next_size_field->max_size() << " m" << std::endl;
        }
      const bool write_output = last && config.write_vtu;
      std::vector<std::pair<double, std::string>> pvd;
      if (write_output)
        for (unsigned c = 0; c < config.load_cases.size(); ++c)
          {
            const std::string name = "loadcase_" + std::to_string(c + 1) + ".vtu";
            problem.output_results(result.cases[c].solution, context.output_directory / name);
            pvd.emplace_back(c + 1, name);
          }
      if (write_output)
        {
          io::AtomicOutputFile out(context.output_directory / "loadcases.pvd");
          dealii::DataOutBase::write_pvd_record(out.stream(), pvd);
          out.commit();
        }
      for (const auto *t : {&timer, &problem.get_timer()})
        for (const auto &[name, seconds] : t->get_summary_data(dealii::TimerOutput::total_wall_time))
          result.seconds[name] = seconds;
      result.cg_iterations = problem.get_solve_iterations();
      std::cout << "    CG iterations per solve:";
      for (const unsigned it : result.cg_iterations)
        std::cout << ' ' << it;
      std::cout << std::endl;
      result.wall_time = level_timer.wall_time();
      return result;
    }

    void LoadCellStaticScene::run(const RunContext &context)
    {
      const dealii::Timer run_timer; // wall and process CPU time of the whole series
      std::vector<LevelResult> levels;
      bool                     finished = false;
      while (!finished)
        {
          const fe::MeshSizeField *field =
            levels.empty() || !levels.back().next_size_field ? nullptr : &*levels.back().next_size_field;
          LevelResult level = config.dimension == 2 ? solve_level<2>(context, levels, field)
                                                    : solve_level<3>(context, levels, field);
          finished          = series_finished(levels, level);
          if (!levels.empty())
            levels.back().next_size_field.reset(); // used: free its memory
          levels.push_back(std::move(level));
        }
      write_report(context, levels, run_timer.wall_time(), run_timer.cpu_time());
    }

    assessment::StrengthCriteria LoadCellStaticScene::criteria(const unsigned int c) const
    {
      const double own = config.load_cases[c].required_safety_factor;
      return {config.material.yield_strength, config.material.ultimate_strength,
              own > 0 ? own : config.required_safety_factor, config.safety_rule};
    }

    void LoadCellStaticScene::write_report(const RunContext               &context,
                                           const std::vector<LevelResult> &levels,
                                           const double                    wall_time,
                                           const double                    cpu_time) const
    {
      const LevelResult &finest   = levels.back();
      const double       yield    = config.material.yield_strength;
      const double       ultimate = config.material.ultimate_strength;

      // One verdict per load case (assessment/safety_verdict.h), at the upper edge of the mesh
      // band; the governing case is the one with the least margin, S_b / S_required, the first
      // of those tied to round-off (the rated case and its 150 % overload judged at yield/1.5
      // and yield have the same margin in a linear model).
      nlohmann::json cases = nlohmann::json::array();
      std::vector<assessment::SafetyVerdict> verdicts;
      std::vector<double>                    bands(config.load_cases.size(), 0.0);
      unsigned                               governing = 0;
      for (unsigned c = 0; c < config.load_cases.size(); ++c)
        {
          const double peak = finest.cases[c].solution.peak_body.von_mises;
          if (levels.size() > 1 && peak > 0)
            {
              const double previous = levels[levels.size() - 2].cases[c].solution.peak_body.von_mises;
              bands[c]              = std::abs(peak - previous) / peak;
            }
          verdicts.push_back(assessment::judge_stress(criteria(c), peak, bands[c]));
          const auto margin = [&](const unsigned i) {
            return verdicts[i].safety_factor_with_band / criteria(i).required_safety_factor;
          };
          if (margin(c) < margin(governing) * (1 - 1e-9))
            governing = c;
          const assessment::SafetyVerdict &v = verdicts[c];
          nlohmann::json series = nlohmann::json::array();
          for (const auto &l : levels)
            series.push_back({{"mesh_size_m", l.mesh_size},
                              {"n_dofs", l.n_dofs},
                              {"max_von_mises_Pa", l.cases[c].solution.peak_body.von_mises},
                              {"max_von_mises_nodal_average_Pa",
                               l.cases[c].solution.peak_body_nodal_average.von_mises},
                              {"load_introduction_peak_Pa",
                               l.cases[c].solution.peak_load_introduction.von_mises},
                              {"cg_iterations", l.cg_iterations},
                              {"wall_time_s", l.wall_time}});
          nlohmann::json reactions = nlohmann::json::object();
          for (const auto &[surface, w] : finest.cases[c].solution.surface_wrenches)
            reactions[surface] = {{"force_N", w.force}, {"moment_Nm", w.moment},
                                  {"reference_point_m", w.reference_point}};
          cases.push_back({{"name", config.load_cases[c].load_case.name},
                           {"max_von_mises_Pa", peak},
                           {"max_von_mises_location_m", finest.cases[c].solution.peak_body.location},
                           {"max_von_mises_nodal_average_Pa",
                            finest.cases[c].solution.peak_body_nodal_average.von_mises},
                           {"load_introduction_peak_Pa",
                            finest.cases[c].solution.peak_load_introduction.von_mises},
                           {"load_introduction_peak_location_m",
                            finest.cases[c].solution.peak_load_introduction.location},
                           {"utilization", v.utilization},
                           {"utilization_ultimate", v.utilization_ultimate},
                           {"safety_factor", v.safety_factor},
                           {"safety_factor_with_band", v.safety_factor_with_band},
                           {"required_safety_factor", criteria(c).required_safety_factor},
                           {"convergence_band", v.band},
                           {"verdict", v.verdict()},
                           {"equilibrium_error", std::isnan(finest.cases[c].solution.equilibrium_error)
                                                   ? nlohmann::json(nullptr)
                                                   : nlohmann::json(finest.cases[c].solution.equilibrium_error)},
                           {"surface_wrenches", reactions},
                           {"mesh_convergence", series}});
        }

      // The run's verdict: the governing case's stress, every load case a check.
      const auto                &g        = finest.cases[governing].solution;
      const double               required = criteria(governing).required_safety_factor;
      assessment::SafetyVerdict  overall  = verdicts[governing];
      for (unsigned c = 0; c < config.load_cases.size(); ++c)
        overall.add_check("load case '" + config.load_cases[c].load_case.name + "'",
                          verdicts[c].stress_ok);
      const bool all_pass = overall.pass();

      // The series itself: per mesh its size, DoFs, time and the governing case's peaks.
      nlohmann::json mesh_series = nlohmann::json::array();
      for (unsigned i = 0; i < levels.size(); ++i)
        {
          const auto &l = levels[i];
          nlohmann::json peaks = nlohmann::json::array(), nodal = nlohmann::json::array();
          for (const auto &c : l.cases)
            {
              peaks.push_back(c.solution.peak_body.von_mises);
              nodal.push_back(c.solution.peak_body_nodal_average.von_mises);
            }
          mesh_series.push_back({{"step", i},
                                 {"mesh_size_m", l.mesh_size},
                                 {"smallest_cell_size_m", l.smallest_cell},
                                 {"largest_cell_size_m", l.largest_cell},
                                 {"n_cells", l.n_cells},
                                 {"n_dofs", l.n_dofs},
                                 {"wall_time_s", l.wall_time},
                                 {"max_von_mises_Pa", l.cases[governing].solution.peak_body.von_mises},
                                 {"max_von_mises_nodal_average_Pa",
                                  l.cases[governing].solution.peak_body_nodal_average.von_mises},
                                 {"max_von_mises_by_load_case_Pa", peaks},
                                 {"max_von_mises_nodal_average_by_load_case_Pa", nodal},
                                 {"max_stress_error_indicator",
                                  l.max_indicator > 0 ? nlohmann::json(l.max_indicator) : nlohmann::json(nullptr)}});
        }
      const bool   stress_focused = config.refinement == Refinement::stress_focused;
      const double last_change    = levels.size() > 1 ?
                                      peak_change(levels[levels.size() - 2], levels.back()) :
                                      std::numeric_limits<double>::quiet_NaN();
      nlohmann::json summary = {
        {"scene", "load-cell static"},
        {"governing_load_case", config.load_cases[governing].load_case.name},
        {"max_von_mises_Pa", g.peak_body.von_mises},
        {"max_von_mises_location_m", g.peak_body.location},
        {"max_von_mises_nodal_average_Pa", g.peak_body_nodal_average.von_mises},
        {"load_introduction_peak_Pa", g.peak_load_introduction.von_mises},
        {"yield_strength_Pa", yield},
        {"ultimate_strength_Pa", ultimate},
        {"utilization", overall.utilization},
        {"utilization_ultimate", overall.utilization_ultimate},
        {"safety_factor", overall.safety_factor},
        {"safety_factor_with_band", overall.safety_factor_with_band},
        {"required_safety_factor", required},
        {"safety_rule", config.safety_rule},
        {"convergence_band", overall.band},
        {"verdict", overall.verdict()},
        {"n_dofs", finest.n_dofs},
        {"finite_element_degree", config.fe_settings.degree},
        {"load_cases", cases},
        {"mesh_refinement", stress_focused ? "stress focused" : "uniform"},
        {"peak_tolerance", stress_focused ? nlohmann::json(config.peak_tolerance) : nlohmann::json(nullptr)},
        {"mesh_series_peak_change", std::isnan(last_change) ? nlohmann::json(nullptr) : nlohmann::json(last_change)},
        {"mesh_series_converged", stress_focused ? nlohmann::json(last_change < config.peak_tolerance)
                                                 : nlohmann::json(nullptr)},
        {"mesh_series", mesh_series},
        {"timing_s", finest.seconds},
        {"wall_time_s", wall_time},
        {"peak_resident_memory_bytes", peak_resident_memory_bytes()},
        {"cpu_time_s", cpu_time}};
      io::write_json(context.output_directory / "summary.json", summary);

      // report.md
      io::MarkdownReport report;
      report.heading(1, "Load-cell static safety report");
      report.paragraph(std::string("**Verdict: ") + (all_pass ? "PASS" : "FAIL") +
                       "** — every load case must keep yield strength / (peak von Mises × (1 + "
                       "mesh band)) at or above its required safety factor. Governing case: '" +
                       config.load_cases[governing].load_case.name + "', safety factor " +
                       format_number(overall.safety_factor, 3) + " (" +
                       format_number(overall.safety_factor_with_band, 3) +
                       " with the band) against " + format_number(required, 3) + " required.");
      report.heading(2, "Model");
      report.bullet("Mesh: `" + config.mesh_file.string() + "`, " + std::to_string(config.dimension) +
                    "-D, finest level " + format_number(finest.mesh_size) + " m bulk size, " +
                    std::to_string(finest.n_cells) + " cells, " + std::to_string(finest.n_dofs) + " DoFs");
      std::string geometry;
      for (const auto &[k, v] : config.geometry_parameters)
        geometry += (geometry.empty() ? "" : ", ") + k + " = " + format_number(v);
      if (!geometry.empty())
        report.bullet("Geometry parameters: " + geometry);
      report.bullet("Elements: degree " + std::to_string(config.fe_settings.degree) +
                    " Lagrange (tetrahedra: FE_SimplexP; hexahedra: FE_Q), linear elasticity, small strain");
      report.bullet("Material: " + config.material.name + ", E = " +
                    format_number(config.material.youngs_modulus / 1e9) + " GPa, ν = " +
                    format_number(config.material.poissons_ratio) + ", ρ = " +
                    format_number(config.material.density) + " kg/m³, yield " +
                    format_number(yield / 1e6) + " MPa, ultimate " + format_number(ultimate / 1e6) + " MPa");
      std::string supports;
      for (const auto &s : config.supports)
        supports += (supports.empty() ? "" : ", ") + ("`" + s.surface + "`") + (s.is_clamp() ? " clamped" : " prescribed");
      report.bullet("Supports: " + supports);
      report.bullet("Required safety factor on yield: " + format_number(config.required_safety_factor) +
                    (config.safety_rule.empty() ? "" : " (" + config.safety_rule + ")"));
      report.paragraph("");

      report.heading(2, "Load cases and results (finest mesh)");
      std::vector<std::vector<std::string>> rows;
      for (unsigned c = 0; c < config.load_cases.size(); ++c)
        {
          const auto &lc = config.load_cases[c].load_case;
          std::string loads;
          for (const auto &l : lc.remote_loads)
            loads += "F = (" + format_number(l.force[0]) + ", " + format_number(l.force[1]) + ", " +
                     format_number(l.force[2]) + ") N on `" + l.surface + "` (" +
                     (l.coupling == fe::Coupling::rigid ? "rigid" : "averaging") + ")";
          for (const auto &t : lc.tractions)
            loads += (loads.empty() ? "" : "; ") + ("traction on `" + t.first + "`");
          for (const auto &p : lc.pressures)
            loads += (loads.empty() ? "" : "; ") + ("pressure " + format_number(p.second) + " Pa on `" + p.first + "`");
          const auto &peak = finest.cases[c].solution.peak_body;
          const auto &v    = verdicts[c];
          rows.push_back({lc.name, loads, format_number(peak.von_mises / 1e6),
                          "(" + format_number(peak.location[0] * 1e3, 3) + ", " +
                            format_number(peak.location[1] * 1e3, 3) + ", " +
                            format_number(peak.location[2] * 1e3, 3) + ")",
                          format_number(bands[c] * 100, 2) + " %",
                          format_number(v.utilization, 3), format_number(v.utilization_ultimate, 3),
                          format_number(v.safety_factor, 3),
                          format_number(criteria(c).required_safety_factor, 3), v.verdict()});
        }
      report.table({"load case", "loads", "peak σ_vm (MPa)", "at (mm)", "mesh band", "utilisation (yield)",
                    "utilisation (ultimate)", "safety factor", "required", "verdict"},
                   rows);
      report.paragraph("Peak σ_vm is the largest von Mises stress of the FE field (evaluated at every "
                       "cell vertex, where the piecewise-polynomial stress of a simplex takes its extremes) "
                       "outside the load-introduction zones. The mesh band is the relative change of that "
                       "peak between the two finest meshes; the verdict applies it on the unsafe side.");

      report.heading(2, "Load introduction (reported apart)");
      report.paragraph("Within " + format_number(config.fe_settings.load_introduction_distance * 1e3) +
                       " mm of a clamped or rigidly coupled surface the idealised boundary condition "
                       "creates a stress singularity at the edge of the constraint: its peak grows without "
                       "bound under refinement and says nothing about the real, bolted part, so it is "
                       "listed here and kept out of the verdict.");
      rows.clear();
      for (unsigned c = 0; c < config.load_cases.size(); ++c)
        {
          std::string series;
          for (const auto &l : levels)
            series += (series.empty() ? "" : " → ") +
                      format_number(l.cases[c].solution.peak_load_introduction.von_mises / 1e6, 4);
          rows.push_back({config.load_cases[c].load_case.name, series});
        }
      report.table({"load case", "load-introduction peak σ_vm over the mesh series (MPa)"}, rows);

      report.heading(2, "Mesh convergence");
      if (stress_focused)
        report.paragraph("Stress-focused series: each mesh after the first is the geometry remeshed "
                         "on a size field from the previous solution's recovery-based (Zienkiewicz–Zhu) "
                         "stress error indicator, refined by " + format_number(config.refinement_ratio, 4) +
                         " per step where it is largest. " +
                         (std::isnan(last_change) ?
                            std::string("**Not converged**: the first mesh already reached 'Maximum DoFs', "
                                        "so there is no second mesh and no band.") :
                          last_change < config.peak_tolerance ?
                            "Converged: the governing peak changed by " + format_number(last_change * 100, 3) +
                              " % on the last step, below the " + format_number(config.peak_tolerance * 100, 3) +
                              " % tolerance." :
                            "**Not converged**: the last step changed the governing peak by " +
                              format_number(last_change * 100, 3) + " % (tolerance " +
                              format_number(config.peak_tolerance * 100, 3) +
                              " %); the series stopped at its step or DoF limit.") +
                         " The mesh size column gives the largest target size, the cell sizes the "
                         "range of mean edge lengths.");
      std::vector<std::string> header = {"mesh size (m)", "cell sizes (m)", "cells", "DoFs", "wall time (s)"};
      for (const auto &lc : config.load_cases)
        header.push_back(lc.load_case.name + " (MPa)");
      header.push_back("CG iterations of each solve");
      rows.clear();
      for (const auto &l : levels)
        {
          std::vector<std::string> row = {format_number(l.mesh_size),
                                          format_number(l.smallest_cell, 3) + "–" + format_number(l.largest_cell, 3),
                                          std::to_string(l.n_cells), std::to_string(l.n_dofs),
                                          format_number(l.wall_time, 3)};
          std::string its;
          for (const auto &c : l.cases)
            row.push_back(format_number(c.solution.peak_body.von_mises / 1e6, 5));
          for (const unsigned it : l.cg_iterations)
            its += (its.empty() ? "" : "/") + std::to_string(it);
          row.push_back(its);
          rows.push_back(row);
        }
      report.table(header, rows);

      report.heading(2, "Equilibrium check (finest mesh)");
      rows.clear();
      for (unsigned c = 0; c < config.load_cases.size(); ++c)
        {
          std::string wrenches;
          for (const auto &[surface, w] : finest.cases[c].solution.surface_wrenches)
            wrenches += (wrenches.empty() ? "" : "; ") +
                        ("`" + surface + "`: F = (" + format_number(w.force[0]) + ", " +
                         format_number(w.force[1]) + ", " + format_number(w.force[2]) + ") N");
          const double e = finest.cases[c].solution.equilibrium_error;
          rows.push_back({config.load_cases[c].load_case.name, wrenches,
                          std::isnan(e) ? "n/a" : format_number(e, 2)});
        }
      report.table({"load case", "wrench received by each surface", "‖Σ reactions + loads‖ / ‖loads‖"}, rows);

      report.heading(2, "Assumptions");
      report.bullet("Linear elasticity, small strains and rotations; no contact, no preload, no plasticity.");
      report.bullet("Threads are not modelled: the tapped holes' walls are the load-introduction surfaces, "
                    "tied to the bolt by a rigid (RBE2-like) or averaging (RBE3-like) coupling.");
      report.bullet("Curved boundaries are faceted (first-order gmsh geometry), which caps the convergence "
                    "rate of degree-2 stresses near the slot roots (doc/validation.md §4); the mesh "
                    "band covers the resulting error.");
      report.paragraph("");

      report.heading(2, "Timing (finest mesh)");
      rows.clear();
      for (const auto &[name, seconds] : finest.seconds)
        rows.push_back({name, format_number(seconds, 3)});
      rows.push_back({"whole run (all levels)", format_number(wall_time, 3)});
      report.table({"section", "wall time (s)"}, rows);
      report.write(context.output_directory / "report.md");

      std::cout << "  verdict: " << overall.verdict() << ", governing '"
                << config.load_cases[governing].load_case.name << "', peak "
                << g.peak_body.von_mises / 1e6 << " MPa, safety factor "
                << overall.safety_factor << std::endl;
    }
  } // namespace

  std::unique_ptr<Scene> create_load_cell_static_scene()
  {
    return std::make_unique<LoadCellStaticScene>();
  }
} // namespace seiche::app

// Run time against error of the static FE solve: the S-beam load cell
// (meshes/s_beam_loadcell.geo with the dimensions of prm/loadcell_static.prm) clamped on
// `bottom_load`, its `top_load` surface rigidly coupled to a remote force of 1961.33 N
// (200 kgf) along +z, solved with degree 1 and 2 over a series of gmsh mesh sizes. For every
// run it prints and writes as CSV: mesh size, DoFs, the TimerOutput seconds of setup,
// assembly, preconditioner and solve, the most CG iterations of any solve, and the peak von
// Mises stress of the body with its error against a reference: the Richardson extrapolation
// of the three finest degree-2 peaks when they converge monotonically, else the finest
// degree-2 peak.
//
// The rigid coupling is master–slave by default (one solve per load case); `--coupling
// unit-motions` selects the former superposition of unit rigid motions (one CG solve per rigid
// mode, 6, and one for the load case). `--solver cholesky` factorises the condensed system
// with CHOLMOD instead of AMG-CG; "factorisation" is then its time and "solve" the
// back-substitution. `--threshold`, `--aggregation`, `--smoother`, `--sweeps`, `--higher-order`
// set ML's aggregation threshold, smoothed or plain aggregation, smoother type and sweeps, and
// whether it gets its higher-order-elements setting. The peak resident memory of the process so far (getrusage) is printed
// per run.
//
//   seiche_fe_benchmark [--geo FILE] [--geometry NAME=VALUE,...] [--size-parameter NAME]
//                       [--degrees 1,2]
//                       [--sizes h1,h2,... | --sizes-p1 ... --sizes-p2 ...]
//                       [--clamp GROUP] [--load GROUP] [--force Fx,Fy,Fz]
//                       [--zone DISTANCE] [--csv FILE]
//                       [--solver cg|cholesky] [--coupling master-slave|unit-motions]
//                       [--threshold T] [--smoother NAME] [--sweeps N]
//                       [--aggregation smoothed|plain] [--higher-order true|false]
#include <seiche/fe/elasticity_problem.h>

#include <deal.II/base/mpi.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using namespace seiche::fe;

  std::vector<double> parse_list(const std::string &text)
  {
    std::vector<double> values;
    std::stringstream   in(text);
    for (std::string item; std::getline(in, item, ',');)
      values.push_back(std::stod(item));
    return values;
  }

  struct Options
  {
    std::filesystem::path geo = std::filesystem::path(SEICHE_SOURCE_DIR) / "meshes/s_beam_loadcell.geo";
    std::string           size_parameter = "mesh_size";
    /// Further .geo parameters: by default the load cell of prm/loadcell_static.prm.
    std::map<std::string, double> geometry = {{"slot_height", 0.004}, {"beam_depth", 0.024},
                                              {"wall_width", 0.019}, {"fillet_radius", 0.0015}};
    /// Bulk element sizes per degree, a factor √2 apart (Richardson needs a constant
    /// ratio); degree 1 goes finer, to compare the two at equal DoFs.
    std::map<unsigned, std::vector<double>> sizes = {{1, {0.002, 0.0014142, 0.001}},
                                                     {2, {0.004, 0.0028284, 0.002}}};
    std::vector<double>   degrees        = {1, 2};
    std::string           clamp = "bottom_load", load = "top_load";
    Vector3               force = {{0, 0, 1961.33}};
    /// Stresses closer than this to the clamp or the coupling are the load introduction's.
    double                zone = 0.002;
    std::filesystem::path csv  = "fe_benchmark.csv";
    ElasticityProblem<3>::Settings solver;
  };

  double peak_rss_bytes()
  {
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    return 1024.0 * usage.ru_maxrss; // kB on Linux
  }

  Options parse(int argc, char **argv)
  {
    Options o;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        if (i + 1 >= argc)
          throw std::invalid_argument("option '" + arg + "' needs a value");
        const std::string value = argv[++i];
        if (arg == "--geo")
          o.geo = value;
        else if (arg == "--size-parameter")
          o.size_parameter = value;
        else if (arg == "--geometry")
          {
            // NAME=VALUE,NAME=VALUE,... replaces the defaults ("" for the .geo's own).
            o.geometry.clear();
            std::stringstream in(value);
            for (std::string item; std::getline(in, item, ',');)
              {
                const auto eq = item.find('=');
                if (eq == std::string::npos)
                  throw std::invalid_argument("--geometry: '" + item + "' is not NAME=VALUE");
                o.geometry[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
              }
          }
        else if (arg == "--sizes")
          o.sizes[1] = o.sizes[2] = parse_list(value);
        else if (arg == "--sizes-p1")
          o.sizes[1] = parse_list(value);
        else if (arg == "--sizes-p2")
          o.sizes[2] = parse_list(value);
        else if (arg == "--degrees")
          o.degrees = parse_list(value);
        else if (arg == "--clamp")
          o.clamp = value;
        else if (arg == "--load")
          o.load = value;
        else if (arg == "--force")
          {
            const auto f = parse_list(value);
            if (f.size() != 3)
              throw std::invalid_argument("--force needs three components Fx,Fy,Fz");
            o.force = {{f[0], f[1], f[2]}};
          }
        else if (arg == "--zone")
          o.zone = std::stod(value);
        else if (arg == "--csv")
          o.csv = value;
        else if (arg == "--solver")
          {
            if (value != "cg" && value != "cholesky")
              throw std::invalid_argument("--solver takes cg or cholesky");
            o.solver.solver = value == "cg" ? LinearSolver::amg_cg : LinearSolver::cholesky;
          }
        else if (arg == "--coupling")
          {
            if (value != "master-slave" && value != "unit-motions")
              throw std::invalid_argument("--coupling takes master-slave or unit-motions");
            o.solver.rigid_coupling = value == "master-slave" ? RigidCouplingMethod::master_slave :
                                                                RigidCouplingMethod::unit_motions;
          }
        else if (arg == "--threshold")
          o.solver.aggregation_threshold = std::stod(value);
        else if (arg == "--smoother")
          o.solver.smoother_type = value;
        else if (arg == "--sweeps")
          o.solver.smoother_sweeps = std::stoi(value);
        else if (arg == "--higher-order")
          o.solver.higher_order_elements = value == "true";
        else if (arg == "--aggregation")
          {
            if (value != "smoothed" && value != "plain")
              throw std::invalid_argument("--aggregation takes smoothed or plain");
            o.solver.smoothed_aggregation = value == "smoothed";
          }
        else
          throw std::invalid_argument("unknown option '" + arg + "'");
      }
    return o;
  }

  struct Run
  {
    unsigned int degree;
    double       size;
    unsigned int n_cells;
    std::size_t  n_dofs;
    double       mesh_s, setup_s, assembly_s, preconditioner_s, solve_s, total_s;
    double       factorisation_s, peak_rss;
    unsigned int cg_iterations, cg_solves;
    double       peak_body, peak_zone, force_balance;
    Vector3      peak_location;
  };

  Run run(const Options &o, const unsigned int degree, const double size)
  {
    Run        r{};
    r.degree = degree;
    r.size   = size;
    const auto t0 = std::chrono::steady_clock::now();
    auto parameters              = o.geometry;
    parameters[o.size_parameter] = size;
    // The .msh goes next to the CSV, with the benchmark's other results.
    dealii::Triangulation<3> triangulation;
    const PhysicalGroups     groups =
      read_mesh<3>(o.geo, parameters, std::filesystem::absolute(o.csv).parent_path(),
                   "fe_benchmark_" + std::to_string(size) + ".msh", triangulation);
    r.n_cells = triangulation.n_active_cells();
    r.mesh_s  = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    ElasticityProblem<3>::Settings settings = o.solver;
    settings.degree                     = degree;
    settings.load_introduction_distance = o.zone;
    ElasticityProblem<3> problem(triangulation, groups, IsotropicElasticMaterial(), settings);
    problem.setup_system({Support{o.clamp}}, {o.load});
    problem.assemble_system();
    LoadCase rated;
    rated.name         = "rated load";
    rated.remote_loads = {RemoteLoad{o.load, o.force, {{0, 0, 0}}, Coupling::rigid, {}}};
    const StaticSolution solution = problem.solve(rated);

    const auto times = problem.get_timer().get_summary_data(dealii::TimerOutput::total_wall_time);
    auto calls       = problem.get_timer().get_summary_data(dealii::TimerOutput::n_calls);
    r.cg_solves      = static_cast<unsigned>(calls["CG solve"] + calls["Cholesky solve"]);

    // CG iterations: the most any solve took (with unit motions, those of the coupling; the
    // load case, loaded only through it, then needs none).
    for (const unsigned n : problem.get_solve_iterations())
      r.cg_iterations = std::max(r.cg_iterations, n);
    auto seconds = [&times](const std::string &section) {
      const auto it = times.find(section);
      return it == times.end() ? 0.0 : it->second;
    };
    r.n_dofs           = problem.get_dof_handler().n_dofs();
    r.setup_s          = seconds("setup");
    r.assembly_s       = seconds("assembly");
    r.preconditioner_s = seconds("preconditioner setup");
    r.solve_s          = seconds("CG solve") + seconds("Cholesky solve");
    r.factorisation_s  = seconds("Cholesky factorisation");
    r.total_s          = 0;
    for (const auto &[section, s] : times)
      r.total_s += s;
    r.peak_body     = solution.peak_body.von_mises;
    r.peak_zone     = solution.peak_load_introduction.von_mises;
    r.peak_location = solution.peak_body.location;
    // The clamp's reaction must balance the applied force.
    r.force_balance = solution.equilibrium_error;
    r.peak_rss      = peak_rss_bytes();
    return r;
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  try
    {
      const Options    o = parse(argc, argv);
      for (const double degree : o.degrees)
        if (o.sizes.count(static_cast<unsigned>(degree)) == 0 || degree != std::floor(degree))
          throw std::invalid_argument("--degrees: degree " + std::to_string(degree) +
                                      " has no mesh sizes (degrees 1 and 2 are benchmarked)");
      std::vector<Run> runs;
      for (const double degree : o.degrees)
        for (const double size : o.sizes.at(static_cast<unsigned>(degree)))
          {
            runs.push_back(run(o, static_cast<unsigned>(degree), size));
            const Run &r = runs.back();
            std::printf("degree %u, h = %g: %zu DoFs, %u CG iterations, %.2f s, peak %.2f MPa, "
                        "peak resident memory %.2f GB\n",
                        r.degree, r.size, r.n_dofs, r.cg_iterations, r.total_s, r.peak_body / 1e6,
                        r.peak_rss / 1e9);
            std::fflush(stdout);
          }

      // Reference: Richardson from the three finest degree-2 (else highest-degree) runs,
      // with the observed order, when their peaks change monotonically; else the finest.
      std::vector<const Run *> best;
      unsigned                 top_degree = 0;
      for (const Run &r : runs)
        top_degree = std::max(top_degree, r.degree);
      for (const Run &r : runs)
        if (r.degree == top_degree)
          best.push_back(&r);
      std::sort(best.begin(), best.end(), [](const Run *a, const Run *b) { return a->size > b->size; });
      double      reference = best.back()->peak_body;
      std::string reference_kind = "finest degree-" + std::to_string(top_degree) + " run";
      if (best.size() >= 3)
        {
          const Run   &c = *best[best.size() - 3], &m = *best[best.size() - 2], &f = *best.back();
          const double d1 = m.peak_body - c.peak_body, d2 = f.peak_body - m.peak_body;
          const double ratio_cm = c.size / m.size, ratio_mf = m.size / f.size;
          if (d1 * d2 > 0 && std::abs(d2) < std::abs(d1) && std::abs(ratio_cm - ratio_mf) < 1e-3 * ratio_mf)
            {
              const double p = std::log(d1 / d2) / std::log(ratio_mf);
              reference      = f.peak_body + d2 / (std::pow(ratio_mf, p) - 1);
              std::ostringstream k;
              k << "Richardson extrapolation (observed order " << p << ") of the three finest degree-"
                << top_degree << " runs";
              reference_kind = k.str();
            }
        }

      std::ofstream csv(o.csv);
      csv << "degree,mesh_size_m,cells,dofs,mesh_s,setup_s,assembly_s,preconditioner_s,solve_s,"
             "total_fe_s,cg_solves,cg_iterations,peak_von_mises_body_Pa,peak_x_m,peak_y_m,"
             "peak_z_m,peak_von_mises_load_introduction_Pa,peak_error_rel,reaction_imbalance_rel,"
             "factorisation_s,peak_rss_bytes\n";
      std::printf("\nreference peak: %.3f MPa, %s\n", reference / 1e6, reference_kind.c_str());
      std::printf("%3s %9s %8s %9s %7s %7s %8s %8s %8s %8s %6s %5s %11s %9s  %s\n", "p", "h [m]",
                  "cells", "DoFs", "mesh", "setup", "assembly", "prec/fac", "solve", "total",
                  "solves", "CG", "peak [MPa]", "error", "peak at (x, y, z) [mm]");
      for (const Run &r : runs)
        {
          const double error = (r.peak_body - reference) / reference;
          std::printf("%3u %9.5f %8u %9zu %7.2f %7.2f %8.2f %8.2f %8.2f %8.2f %6u %5u %11.3f %8.2f%%"
                      "  (%.1f, %.1f, %.1f)\n",
                      r.degree, r.size, r.n_cells, r.n_dofs, r.mesh_s, r.setup_s, r.assembly_s,
                      r.preconditioner_s + r.factorisation_s, r.solve_s, r.total_s, r.cg_solves, r.cg_iterations,
                      r.peak_body / 1e6, 100 * error, 1e3 * r.peak_location[0],
                      1e3 * r.peak_location[1], 1e3 * r.peak_location[2]);
          csv << r.degree << ',' << r.size << ',' << r.n_cells << ',' << r.n_dofs << ',' << r.mesh_s
              << ',' << r.setup_s << ',' << r.assembly_s << ',' << r.preconditioner_s << ','
              << r.solve_s << ',' << r.total_s << ',' << r.cg_solves << ',' << r.cg_iterations
              << ',' << r.peak_body << ',' << r.peak_location[0] << ',' << r.peak_location[1]
              << ',' << r.peak_location[2] << ',' << r.peak_zone << ',' << error << ',' << r.force_balance << ','
              << r.factorisation_s << ',' << r.peak_rss << '\n';
        }
      double worst_balance = 0;
      for (const Run &r : runs)
        worst_balance = std::max(worst_balance, r.force_balance);
      std::printf("largest |clamp reaction + applied force| / |force|: %.1e\n", worst_balance);
      std::printf("(seconds: TimerOutput wall times; total = every FE section, meshing apart; "
                  "solves: CG solves in `solve`; CG: the most iterations of one)\n"
                  "CSV: %s\n", o.csv.c_str());
      return 0;
    }
  catch (const std::exception &e)
    {
      std::cerr << "seiche_fe_benchmark: " << e.what() << "\n";
      return 1;
    }
}

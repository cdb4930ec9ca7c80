// reduction_benchmark GEO_FILE OUTPUT_DIR [MESH_SIZE ...]
// For each mesh size (default 0.003 and 0.002 m) and k = 0, 4, 8, 16, 32: the wall time of
// each phase of the reduction (assembly, factorisation, constraint modes, eigen-solve, reduced
// matrices, stress modes, HDF5 write) and the errors against the full FE model: the largest
// relative error of the first 10 flexible frequencies, fixed–free (bottom held) and free–free,
// and the relative error of the peak von Mises of the first three fixed–free modes recovered
// through T. Writes OUTPUT_DIR/reduction_benchmark.csv and a Markdown table on stdout.
#include <seiche/fe/gmsh_mesh.h>
#include <seiche/io/csv_writer.h>
#include <seiche/io/superelement_file.h>
#include <seiche/reduction/craig_bampton_basis.h>

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>

using namespace seiche;

namespace
{
  double max_relative_error(const std::vector<double> &reduced, const std::vector<double> &full)
  {
    double e = 0;
    for (std::size_t j = 0; j < std::min(reduced.size(), full.size()); ++j)
      e = std::max(e, std::abs(reduced[j] / full[j] - 1));
    return e;
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  if (argc < 3)
    {
      std::cerr << "usage: reduction_benchmark GEO_FILE OUTPUT_DIR [MESH_SIZE ...]\n";
      return 1;
    }
  const std::filesystem::path geo = argv[1], out = argv[2];
  std::vector<double>         mesh_sizes;
  for (int i = 3; i < argc; ++i)
    mesh_sizes.push_back(std::stod(argv[i]));
  if (mesh_sizes.empty())
    mesh_sizes = {0.003, 0.002};
  std::filesystem::create_directories(out);

  const std::vector<std::string> phases = {"assembly", "factorisation", "constraint modes",
                                           "eigen-solve", "reduced matrices", "stress modes"};
  std::vector<std::string> columns = {"mesh_size_m", "n_dofs", "k"};
  for (const auto &p : phases)
    columns.push_back("t_" + p + "_s");
  for (const char *c : {"t_write_s", "t_reduction_s", "max_err_fixed_free_10",
                        "max_err_free_10", "err_peak_stress_mode1", "max_err_peak_stress_modes1to3"})
    columns.push_back(c);
  io::CsvWriter csv(out / "reduction_benchmark.csv", columns);

  std::cout << "| mesh size (m) | DOFs | k | reduction (s) | write (s) | max err f1–10 fixed–free | "
               "max err f1–10 free–free | err peak σ_vm mode 1 | max err peak σ_vm modes 1–3 |\n"
               "|---|---|---|---|---|---|---|---|---|\n";
  for (const double h : mesh_sizes)
    {
      const auto msh = out / ("mesh_" + std::to_string(h) + ".msh");
      const auto groups = fe::mesh_geo_file(geo, msh, 3, {{"mesh_size", h}});
      dealii::Triangulation<3> tria;
      fe::read_gmsh_mesh<3>(msh, tria);
      fe::ElasticityProblem<3>::Settings settings;
      settings.load_introduction_distance = 0.002;
      for (const unsigned int k : {0u, 4u, 8u, 16u, 32u})
        {
          reduction::CraigBamptonParameters p;
          p.n_modes = k;
          reduction::CraigBamptonBasis basis(tria, groups, fe::IsotropicElasticMaterial(), settings, p);
          basis.run();
          const auto t0 = std::chrono::steady_clock::now();
          io::write_superelement_file(out / "superelement.h5", basis.superelement());
          const double t_write =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

          const auto &times = basis.phase_wall_times();
          const auto &ref   = basis.reference_frequencies();
          std::vector<double> row = {h, static_cast<double>(basis.get_n_dofs()), static_cast<double>(k)};
          double t_reduction = t_write;
          for (const auto &phase : phases)
            {
              row.push_back(times.at(phase));
              t_reduction += times.at(phase);
            }
          double err_peak1 = 0, err_peak = 0;
          for (std::size_t j = 0; j < ref.full_fixed_free_peak_stress.size(); ++j)
            {
              const double e = std::abs(ref.reduced_fixed_free_peak_stress[j] /
                                          ref.full_fixed_free_peak_stress[j] - 1);
              err_peak = std::max(err_peak, e);
              if (j == 0)
                err_peak1 = e;
            }
          const double e_ff = max_relative_error(ref.reduced_fixed_free, ref.full_fixed_free);
          const double e_f  = max_relative_error(ref.reduced_free, ref.full_free);
          row.insert(row.end(), {t_write, t_reduction, e_ff, e_f, err_peak1, err_peak});
          csv.add_row(row);
          csv.flush();
          std::cout << std::setprecision(3) << "| " << h << " | " << basis.get_n_dofs() << " | " << k
                    << " | " << t_reduction << " | " << t_write << " | " << e_ff << " | " << e_f
                    << " | " << err_peak1 << " | " << err_peak << " |" << std::endl;
        }
    }
  return 0;
}

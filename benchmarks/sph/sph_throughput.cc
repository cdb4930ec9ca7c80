// Throughput of the WCSPH step in particle-steps per second (n_particles × n_steps / time,
// a symplectic step counted once) and neighbour interactions per second, for the 2-D dam
// break and the 3-D sloshing tank at two resolutions, on 1 and 2 threads.
//   sph_throughput [output.csv] [steps]
#include <seiche/io/csv_writer.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <omp.h>

#include <chrono>
#include <ctime>
#include <iostream>
#include <memory>
#include <string>

using namespace seiche::sph;

namespace
{
  template <int dim>
  std::unique_ptr<WeaklyCompressibleSPH<dim>>
  make(const FluidParameters &prm, const RectangularTank &tank,
       const std::function<bool(const Eigen::Matrix<double, dim, 1> &)> &is_fluid)
  {
    const auto particles = generate_tank_particles<dim>(tank, prm, is_fluid);
    auto       sph       = std::make_unique<WeaklyCompressibleSPH<dim>>(prm);
    sph->add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
    sph->add_wall_body(DynamicBoundaryWall<dim>("tank", particles.wall_positions, RigidBodyState()),
                       particles.wall_densities, particles.particle_mass);
    sph->initialize(0.);
    return sph;
  }

  template <int dim>
  void measure(const std::string &name, WeaklyCompressibleSPH<dim> &sph, const int steps,
               const int threads, seiche::io::CsvWriter &csv)
  {
    omp_set_num_threads(threads);
    for (int k = 0; k < 20; ++k)
      sph.step();
    std::uint64_t interactions = 0;
    const auto    start        = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (int k = 0; k < steps; ++k)
      {
        sph.step();
        interactions += 2 * sph.n_interactions(); // two force evaluations per step
      }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double rate = double(sph.n_particles()) * steps / seconds;
    csv.add_row({double(dim), double(sph.n_particles()), double(sph.n_fluid_particles()),
                 double(threads), double(steps), seconds, cpu_seconds, rate,
                 interactions / seconds});
    std::cout << name << ": " << sph.n_particles() << " particles (" << sph.n_fluid_particles()
              << " fluid), " << threads << " thread(s): " << rate / 1e6
              << " M particle-steps/s, " << interactions / seconds / 1e6
              << " M interactions/s (CPU time " << cpu_seconds << " s of " << seconds
              << " s wall)" << std::endl;
  }
} // namespace

int main(int argc, char **argv)
{
  const std::string out   = argc > 1 ? argv[1] : "sph_throughput.csv";
  const int         steps = argc > 2 ? std::stoi(argv[2]) : 200;
  const int         max_threads = argc > 3 ? std::stoi(argv[3]) : 2;
  seiche::io::CsvWriter csv(out, {"dim", "n_particles", "n_fluid_particles", "threads", "steps",
                                  "seconds", "cpu_seconds", "particle_steps_per_s", "interactions_per_s"});
  const double a = 0.05715;
  for (const double per_side : {100., 141.})
    {
      FluidParameters prm;
      prm.particle_spacing = a / per_side;
      prm.speed_of_sound   = 10. * std::sqrt(9.81 * a);
      RectangularTank tank;
      tank.length = 6. * a;
      tank.height = 2. * a;
      for (int threads = 1; threads <= max_threads; ++threads)
        {
          auto sph = make<2>(prm, tank, [&](const Eigen::Vector2d &p) {
            return p[0] < -3. * a + a && p[1] < a;
          });
          measure("dam break 2-D a/dx=" + std::to_string(int(per_side)), *sph, steps, threads, csv);
        }
    }
  for (const double dx : {0.012, 0.008})
    {
      FluidParameters prm;
      prm.particle_spacing = dx;
      prm.speed_of_sound   = 10. * std::sqrt(9.81 * 0.40125);
      RectangularTank tank;
      for (int threads = 1; threads <= max_threads; ++threads)
        {
          auto sph = make<3>(prm, tank, [](const Eigen::Vector3d &p) { return p[2] < 0.40125; });
          measure("sloshing tank 3-D dx=" + std::to_string(dx), *sph, steps / 4, threads, csv);
        }
    }
}

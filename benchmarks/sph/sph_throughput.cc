// Throughput of the WCSPH step in particle-steps per second (n_particles × n_steps / time in
// the time loop, fluid and wall particles counted, a symplectic step counted once, as in the
// summary.json contract) and neighbour interactions per second (ordered particle–neighbour
// pairs within the support, summed over both force evaluations of a step), for the 2-D dam
// break (Martin and Moyce column a = 57.15 mm, tank 6a × 2a) and the 3-D sloshing tank at 75 %
// fill, each at two resolutions, on 1 … max threads, and the scaling of the cost with the
// particle count (2-D dam break, one thread). Wall-clock and CPU time are both written, with the
// 1-minute load average at the start of each measurement: on a shared machine the CPU-time rate
// is the figure that does not depend on the load.
//   sph_throughput [output.csv] [steps] [max threads] [all|dambreak|tank|scaling]
//                  [cells per support: 1 (3^dim blocks of 2h cells, default) or 2 (5^dim of h)]
//                  [adaptive (the solver picks 1 … threads per step, the default) | fixed]
//                  [smoothing length coefficient of the 3-D tank: h = coefh √3 Δx, default 1]
//                  [CFL, default 0.2]
// The rate normalised by the acoustic time (fluid particles × simulated time × c0/Δx per
// wall-clock second) compares schemes with different time steps and sound speeds.
#include <seiche/base/physical_constants.h>
#include <seiche/sph/openmp_environment.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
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

  /// The dam break of the benchmark with a/Δx particles across the column.
  unsigned int cells_per_support = 1;
  bool         adaptive_threads  = true;
  double       tank_coefh        = 1.;
  double       cfl               = 0.2;

  std::unique_ptr<WeaklyCompressibleSPH<2>> make_dam_break(const double per_side)
  {
    const double    a = 0.05715;
    FluidParameters prm = FluidParameters::dbc_set();
    prm.cells_per_support = cells_per_support;
    prm.particle_spacing = a / per_side;
    prm.speed_of_sound   = 10. * std::sqrt(seiche::physical_constants::gravity * a);
    prm.cfl              = cfl;
    RectangularTank tank;
    tank.length = 6. * a;
    tank.height = 2. * a;
    return make<2>(prm, tank, [&](const Eigen::Vector2d &p) {
      return p[0] < -3. * a + a && p[1] < a;
    });
  }

  std::unique_ptr<WeaklyCompressibleSPH<3>> make_sloshing_tank(const double dx)
  {
    FluidParameters prm = FluidParameters::dbc_set();
    prm.cells_per_support = cells_per_support;
    prm.smoothing_length_coefficient = tank_coefh;
    prm.particle_spacing = dx;
    prm.speed_of_sound   = 10. * std::sqrt(seiche::physical_constants::gravity * 0.40125);
    prm.cfl              = cfl;
    RectangularTank tank;
    return make<3>(prm, tank, [](const Eigen::Vector3d &p) { return p[2] < 0.40125; });
  }

  template <int dim>
  void measure(const std::string &scene, const double resolution,
               WeaklyCompressibleSPH<dim> &sph, const int steps, const int threads,
               std::ofstream &csv)
  {
    omp_set_num_threads(threads);
    sph.set_adaptive_threads(adaptive_threads);
    for (int k = 0; k < 10; ++k)
      sph.step();
    double load[1] = {0.};
    if (getloadavg(load, 1) < 1)
      load[0] = -1.;
    std::uint64_t      interactions = 0;
    double             team_sum     = 0;
    const double       t_start      = sph.time();
    const auto         start        = std::chrono::steady_clock::now();
    const std::clock_t cpu_start    = std::clock();
    for (int k = 0; k < steps; ++k)
      {
        sph.step();
        interactions += 2 * sph.n_interactions(); // two force evaluations per step
        team_sum += sph.last_thread_count();
      }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double particle_steps = double(sph.n_particles()) * steps;
    const double acoustic_units = double(sph.n_fluid_particles()) * (sph.time() - t_start) *
                                  sph.parameters().speed_of_sound /
                                  sph.parameters().particle_spacing;
    csv << scene << ',' << resolution << ',' << dim << ',' << sph.n_particles() << ','
        << sph.n_fluid_particles() << ',' << threads << ',' << steps << ',' << seconds << ','
        << cpu_seconds << ',' << particle_steps / seconds << ',' << interactions / seconds << ','
        << particle_steps / cpu_seconds << ',' << load[0] << ',' << adaptive_threads << ','
        << team_sum / steps << ',' << sph.smoothing_length() / sph.parameters().particle_spacing
        << ',' << sph.parameters().cfl << ',' << acoustic_units / seconds << std::endl;
    std::cout << scene << " " << resolution << ": " << sph.n_particles() << " particles ("
              << sph.n_fluid_particles() << " fluid), " << threads
              << " thread(s): " << particle_steps / seconds / 1e6 << " M particle-steps/s, "
              << interactions / seconds / 1e6 << " M interactions/s; "
              << particle_steps / cpu_seconds / 1e6 << " M per CPU second (CPU " << cpu_seconds
              << " s of " << seconds << " s wall, load " << load[0] << "; "
              << (adaptive_threads ? "adaptive" : "fixed") << ", mean thread count "
              << team_sum / steps << ", h/dx " << sph.smoothing_length() / sph.parameters().particle_spacing
              << ", CFL " << sph.parameters().cfl << ", " << acoustic_units / seconds / 1e6
              << " M fluid particle acoustic units/s)" << std::endl;
  }
} // namespace

int main(int argc, char **argv)
{
  // The OpenMP settings of the `seiche` executable, so that the rates are those users get.
  ensure_openmp_environment(argv);
  const std::string out         = argc > 1 ? argv[1] : "sph_throughput.csv";
  const int         steps       = argc > 2 ? std::stoi(argv[2]) : 200;
  const int         max_threads = argc > 3 ? std::stoi(argv[3]) : 2;
  const std::string which       = argc > 4 ? argv[4] : "all";
  cells_per_support             = argc > 5 ? unsigned(std::stoi(argv[5])) : 1u;
  const std::string threading   = argc > 6 ? argv[6] : "adaptive";
  adaptive_threads              = threading == "adaptive";
  tank_coefh                    = argc > 7 ? std::stod(argv[7]) : 1.;
  cfl                           = argc > 8 ? std::stod(argv[8]) : 0.2;
  if (steps < 1 || max_threads < 1 || (cells_per_support != 1 && cells_per_support != 2) ||
      (which != "all" && which != "dambreak" && which != "tank" && which != "scaling") ||
      (threading != "adaptive" && threading != "fixed") || !(tank_coefh > 0.) ||
      !(cfl > 0.))
    {
      std::cerr << "usage: sph_throughput [output.csv] [steps >= 1] [max threads >= 1] "
                   "[all|dambreak|tank|scaling] [cells per support 1|2] [adaptive|fixed] "
                   "[3-D smoothing length coefficient > 0] [CFL > 0]\n";
      return 1;
    }
  // resolution: a/Δx for the dam break, Δx (m) for the tank.
  std::ofstream csv(out);
  if (!csv)
    {
      std::cerr << "sph_throughput: cannot write " << out << "\n";
      return 1;
    }
  csv << "scene,resolution,dim,n_particles,n_fluid_particles,threads,steps,seconds,cpu_seconds,"
         "particle_steps_per_s,interactions_per_s,particle_steps_per_cpu_s,load_average,"
         "adaptive_threads,mean_thread_count,smoothing_length_over_spacing,cfl,"
         "fluid_acoustic_units_per_s\n";
  if (which == "all" || which == "dambreak")
    for (const double per_side : {100., 141.})
      for (int threads = 1; threads <= max_threads; ++threads)
        measure("dam_break_2d", per_side, *make_dam_break(per_side), steps, threads, csv);
  if (which == "all" || which == "tank")
    for (const double dx : {0.012, 0.008})
      for (int threads = 1; threads <= max_threads; ++threads)
        measure("sloshing_tank_3d", dx, *make_sloshing_tank(dx), std::max(1, steps / 4),
                threads, csv);
  if (which == "all" || which == "scaling")
    for (const double per_side : {50., 71., 100., 141., 200., 283.})
      measure("dam_break_2d_scaling", per_side, *make_dam_break(per_side),
              std::max(1, int(steps * 141. / per_side)), 1, csv);
}

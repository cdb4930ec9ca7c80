// Time to solution against accuracy: what a larger time step (the CFL number of
// dt = CFL min(√(h/|a|max), h/(c_max + h ν_max)), Monaghan and Kos 1999) costs in accuracy on
// three references, and what it gains in speed:
//  - the 2-D dam break (Martin and Moyce's n² = 2 column, doc/validation.md §3) at a/Δx = 80
//    (12 800 fluid particles): the signed lead and mean |ΔZ| of the front over the table;
//  - water at rest in the reference tank (Δx = 10 mm): the pressure 50 mm above the bottom at
//    the centre, mean over 1–2 s, against ρ0 g (d − z);
//  - the small forced sway of the reference tank (A = 10 mm, T = 3 s, C² ramp over one period
//    after 1 s at rest, Δx = 10 mm): the forcing harmonic of Fx against linear theory
//    (Faltinsen and Timokha 2009, doc/validation.md §2).
// Speed as fluid particle-steps per second and normalised by the acoustic time every explicit
// scheme must resolve: fluid particles × simulated time × c0/Δx per wall-clock second, the
// figure that compares schemes with different time steps (benchmarks/sph/README.md).
//   sph_time_step_accuracy [output.csv] [cfl ...]   (default 0.2 0.3 0.4 0.5 0.6 0.8)
// CSV: case_index 0 dam break (error: mean ΔZ, second_error: mean |ΔZ|), 1 still water
// (error: p/p_exact − 1), 2 forced sway (error: F/F_linear − 1).
#include <seiche/io/csv_writer.h>
#include <seiche/sph/probes.h>

#include "benchmark_clock.h"
#include "dam_break_setup.h"
#include "forced_sway_setup.h"
#include "tank_setup.h"

#include <chrono>
#include <iostream>
#include <string>

using namespace seiche::sph;
using benchmark_support::load_average;
using benchmark_support::seconds_since;

namespace
{
  constexpr double d = test_support::reference_depth, rho0 = 1000.;
  constexpr double g = seiche::physical_constants::gravity;

  struct Measured
  {
    double        error = 0, second_error = 0; ///< the case's figures (see main)
    std::size_t   n_fluid = 0;
    unsigned long n_steps = 0;
    double        simulated = 0, wall = 0, c0 = 0, dx = 0;
  };

  using test_support::reference_tank;

  FluidParameters reference_fluid(const double cfl)
  {
    FluidParameters prm = test_support::reference_tank_fluid(0.01);
    prm.cfl             = cfl;
    return prm;
  }

  Measured dam_break(const double cfl)
  {
    FluidParameters prm = test_support::martin_moyce_fluid(80.);
    prm.cfl             = cfl;
    const auto r        = test_support::run_martin_moyce(prm, false);
    return {r.errors.mean_signed, r.errors.mean_abs, r.n_fluid_particles, r.n_steps,
            r.simulated_time,     r.wall_time,       prm.speed_of_sound,  prm.particle_spacing};
  }

  Measured still_water(const double cfl)
  {
    const FluidParameters prm = reference_fluid(cfl);
    auto sph = test_support::make_tank_simulation<2>(prm, reference_tank(),
                                                     [](const Eigen::Vector2d &p) { return p[1] < d; });
    sph->initialize(0.);
    const auto              start = std::chrono::steady_clock::now();
    const double            z     = 0.05;
    const PressureProbe<2>  probe(Eigen::Vector2d(0., z));
    double                  mean = 0;
    int                     n    = 0;
    sph->advance_to(1.);
    for (double t = 1.01; t <= 2. + 1e-9; t += 0.01, ++n)
      {
        sph->advance_to(t);
        mean += probe.measure(*sph);
      }
    mean /= n;
    const double p_exact = rho0 * g * (d - z);
    return {mean / p_exact - 1., 0., sph->n_fluid_particles(), sph->n_steps(), sph->time(),
            seconds_since(start), prm.speed_of_sound, prm.particle_spacing};
  }

  Measured forced_sway(const double cfl)
  {
    const FluidParameters prm   = reference_fluid(cfl);
    const auto            start = std::chrono::steady_clock::now();
    const auto            f     = test_support::forced_sway_force(prm, 0.01, 3., 1.);
    return {f.amplitude / f.linear - 1., 0., f.n_fluid_particles, f.n_steps, f.simulated_time,
            seconds_since(start), prm.speed_of_sound, prm.particle_spacing};
  }

} // namespace

int main(int argc, char **argv)
{
  seiche::io::CsvWriter csv(argc > 1 ? argv[1] : "sph_time_step_accuracy.csv",
                            {"cfl", "case_index", "error", "second_error", "n_fluid_particles",
                             "n_steps", "simulated_time_s", "wall_time_s",
                             "fluid_particle_steps_per_s", "acoustic_throughput", "load_at_start"});
  std::vector<double> cfls;
  for (int k = 2; k < argc; ++k)
    cfls.push_back(std::stod(argv[k]));
  if (cfls.empty())
    cfls = {0.2, 0.3, 0.4, 0.5, 0.6, 0.8};
  const std::vector<std::pair<std::string, Measured (*)(double)>> cases = {
    {"dam_break", dam_break}, {"still_water", still_water}, {"forced_sway", forced_sway}};
  for (std::size_t k = 0; k < cases.size(); ++k)
    for (const double cfl : cfls)
      {
        const auto &[name, run] = cases[k];
        const double   load = load_average();
        const Measured m    = run(cfl);
        const double   rate = m.n_fluid * double(m.n_steps) / m.wall;
        const double acoustic = m.n_fluid * m.simulated * m.c0 / m.dx / m.wall;
        csv.add_row({cfl, double(k), m.error, m.second_error, double(m.n_fluid),
                     double(m.n_steps), m.simulated, m.wall, rate, acoustic, load});
        std::cout << name << " CFL " << cfl << ": error " << m.error << " (" << m.second_error
                  << "), " << m.n_steps << " steps, " << m.wall << " s, " << rate / 1e6
                  << " M fluid particle-steps/s, " << acoustic / 1e6
                  << " M acoustic units/s (load " << load << ")" << std::endl;
      }
}

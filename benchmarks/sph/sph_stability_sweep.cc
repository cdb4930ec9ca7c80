// Stress runs: where does each scene go unstable, and how is it reported? CFL, c0 and α
// sweeps of the 2-D dam break (a/Δx = 20), and the prescribed resonant sway of the reference
// tank (A = 0.087 m, T = 1.12 s, Δx = 10 mm) for many periods: no blow-up, mass conserved, no
// wall penetration. Each row: the case, completed or the guard's time and reason.
//   sph_stability_sweep [output.csv] [sway periods]
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/sph/prescribed_sway.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <cmath>
#include <fstream>
#include <iostream>

using namespace seiche::sph;

namespace
{
  struct Outcome
  {
    bool        completed = true;
    double      time      = 0;
    std::string reason;
    double      mass_change = 0;
  };

  Outcome run(const FluidParameters &prm, const RectangularTank &tank,
              const std::function<bool(const Eigen::Vector2d &)> &is_fluid, const double t_end,
              const PrescribedSway *sway)
  {
    Outcome out;
    try
      {
        const auto particles = generate_tank_particles<2>(tank, prm, is_fluid);
        WeaklyCompressibleSPH<2> sph(prm);
        sph.add_fluid(particles.fluid_positions, particles.fluid_densities,
                      particles.particle_mass);
        DynamicBoundaryWall<2> wall("tank", particles.wall_positions, RigidBodyState());
        wall.set_containment(particles.inner_box);
        if (sway)
          wall.set_prescribed_motion([s = *sway](const double t) { return s.state(t); });
        sph.add_wall_body(std::move(wall), particles.wall_densities, particles.particle_mass);
        Eigen::Vector2d margin = Eigen::Vector2d::Constant(0.1 * tank.length);
        if (sway)
          margin[0] += 0.1;
        sph.set_domain(particles.inner_box.min() - margin, particles.inner_box.max() + margin);
        sph.initialize(0.);
        const double m0 = sph.total_fluid_mass();
        sph.advance_to(t_end);
        out.time        = sph.time();
        out.mass_change = sph.total_fluid_mass() / m0 - 1.;
      }
    catch (const SimulationStopped &stop)
      {
        out.completed = false;
        out.time      = stop.time;
        out.reason    = stop.reason;
      }
    return out;
  }
} // namespace

int main(int argc, char **argv)
{
  seiche::io::CsvWriter csv(argc > 1 ? argv[1] : "sph_stability_sweep.csv",
                            {"case", "value", "completed", "time_s", "mass_change"});
  std::ofstream reasons(std::string(argc > 1 ? argv[1] : "sph_stability_sweep.csv") +
                        ".reasons.txt");
  const int periods = argc > 2 ? std::stoi(argv[2]) : 100;

  const double a = 0.05715, g = seiche::physical_constants::gravity;
  RectangularTank dam;
  dam.length = 6. * a;
  dam.height = 2. * a;
  const auto column = [&](const Eigen::Vector2d &p) { return p[0] < -3. * a + a && p[1] < a; };
  FluidParameters base = FluidParameters::dbc_set();
  base.particle_spacing = a / 20.;
  base.speed_of_sound   = 10. * std::sqrt(g * a);
  const double t_dam    = 3.33 * std::sqrt(a / (2. * g));

  const auto report = [&](const int id, const std::string &name, const double value,
                          const Outcome &o) {
    csv.add_row({double(id), value, o.completed ? 1. : 0., o.time, o.mass_change});
    reasons << name << " = " << value << ": "
            << (o.completed ? "completed" : "stopped at t = " + std::to_string(o.time) +
                                              " s: " + o.reason)
            << "\n";
    std::cout << name << " = " << value << ": "
              << (o.completed ? "completed" : "stopped: " + o.reason) << std::endl;
  };
  // case 1: CFL, case 2: c0 / √(g a), case 3: α.
  for (const double cfl : {0.05, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0})
    {
      FluidParameters prm = base;
      prm.cfl             = cfl;
      report(1, "CFL", cfl, run(prm, dam, column, t_dam, nullptr));
    }
  for (const double coefficient : {3., 5., 10., 20., 40.})
    {
      FluidParameters prm = base;
      prm.speed_of_sound  = coefficient * std::sqrt(g * a);
      report(2, "c0/sqrt(g a)", coefficient, run(prm, dam, column, t_dam, nullptr));
    }
  for (const double alpha : {0., 0.001, 0.01, 0.05, 0.1})
    {
      FluidParameters prm = base;
      prm.alpha           = alpha;
      report(3, "alpha", alpha, run(prm, dam, column, t_dam, nullptr));
    }
  // case 4: resonant sway of the reference tank, coarse.
  {
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing = 0.01;
    prm.speed_of_sound   = 10. * std::sqrt(g * 0.40125);
    RectangularTank      tank;
    const PrescribedSway sway(0.087, 1.12, 1., 1.12);
    report(4, "resonant sway periods", periods,
           run(prm, tank, [](const Eigen::Vector2d &p) { return p[1] < 0.40125; },
               1. + periods * 1.12, &sway));
  }
}

// Free sloshing of the reference tank (doc/validation.md §2) from a linear mode-1 surface tilt
// η = a0 cos(k1 (x + L/2)), 2-D: the period of the surface elevation 0.05 m from the +x wall
// (least-squares sinusoid plus linear trend over the whole record) against the particle
// spacing Δx and the initial amplitude a0, with the wall time of each run. Linear theory:
// T1 = 2π/√(g k1 tanh(k1 d)) = 1.1190 s; its weakly nonlinear correction (Tadjbakhsh and
// Keller 1960) is below 0.1 % for k1 a0 < 0.1, so any amplitude dependence seen here is the
// discretisation's. A case may name its wall boundary, DBC (the default) or mDBC.
//   sph_free_sloshing_period [output.csv] [end time s] [dx:a0[:DBC|mDBC] ...]
//   (m, e.g. 0.01:0.012 or 0.007:0.04:mDBC)
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include "sph_references.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

using namespace seiche::sph;

namespace
{
  constexpr double L = 0.874, H = 0.535, d = 0.75 * 0.535, g = seiche::physical_constants::gravity;
} // namespace

int main(int argc, char **argv)
{
  seiche::io::CsvWriter csv(argc > 1 ? argv[1] : "sph_free_sloshing_period.csv",
                            {"dx_m", "a0_m", "a0_over_dx", "n_particles", "n_steps",
                             "wall_time_s", "period_s", "period_error", "mdbc"});
  const double t_end = argc > 2 ? std::stod(argv[2]) : 3.5;
  struct Case
  {
    double       dx, a0;
    WallBoundary wall = WallBoundary::dbc;
  };
  std::vector<Case> cases;
  for (int k = 3; k < argc; ++k)
    {
      const std::string s = argv[k];
      const auto        c = s.find(':'), c2 = s.find(':', c + 1);
      Case              one{std::stod(s.substr(0, c)), std::stod(s.substr(c + 1, c2 - c - 1))};
      if (c2 != std::string::npos)
        {
          const std::string wall = s.substr(c2 + 1);
          if (wall != "DBC" && wall != "mDBC")
            {
              std::cerr << "case '" << s << "': wall boundary '" << wall
                        << "', expected DBC or mDBC" << std::endl;
              return 1;
            }
          one.wall = wall == "mDBC" ? WallBoundary::mdbc : WallBoundary::dbc;
        }
      cases.push_back(one);
    }
  if (cases.empty())
    cases = {{0.014, 0.012}, {0.01, 0.006}, {0.01, 0.012}, {0.01, 0.024}, {0.007, 0.012},
             {0.007, 0.024}, {0.005, 0.024}};
  const double k1 = pi / L, T1 = 2. * pi / std::sqrt(g * k1 * std::tanh(k1 * d));
  for (const auto &[dx, a0, wall_boundary] : cases)
    {
      FluidParameters prm;
      prm.particle_spacing = dx;
      prm.wall_boundary    = wall_boundary;
      prm.speed_of_sound   = 10. * std::sqrt(g * d);
      RectangularTank tank;
      tank.length          = L;
      tank.height          = H;
      const auto particles = generate_tank_particles<2>(tank, prm, [&](const Eigen::Vector2d &p) {
        return p[1] < d + a0 * std::cos(k1 * (p[0] + 0.5 * L));
      });
      WeaklyCompressibleSPH<2> sph(prm);
      sph.add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
      DynamicBoundaryWall<2> wall("tank", particles.wall_positions, RigidBodyState());
      wall.set_containment(particles.inner_box);
      wall.set_ghost_nodes(particles.wall_ghost_nodes);
      sph.add_wall_body(std::move(wall), particles.wall_densities, particles.particle_mass);
      sph.initialize(0.);
      const ElevationProbe<2> probe(Eigen::Vector2d(0.5 * L - 0.05, 0.), H);
      std::vector<double>     t, eta;
      const auto              start = std::chrono::steady_clock::now();
      for (int k = 0; k * 0.01 <= t_end + 1e-9; ++k)
        {
          sph.advance_to(k * 0.01);
          t.push_back(k * 0.01);
          eta.push_back(probe.measure(sph));
        }
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double period =
        references::fitted_period(t, eta, 0.8 * 2. * pi / 1.119, 1.25 * 2. * pi / 1.119);
      csv.add_row({dx, a0, a0 / dx, double(sph.n_particles()), double(sph.n_steps()), seconds,
                   period, period / T1 - 1., wall_boundary == WallBoundary::mdbc ? 1. : 0.});
      std::cout << (wall_boundary == WallBoundary::mdbc ? "mDBC" : "DBC") << ", dx = " << dx << " m, a0 = " << a0 << " m: period " << period << " s ("
                << 100. * (period / T1 - 1.) << " % from T1 = " << T1 << " s), " << seconds
                << " s" << std::endl;
    }
}

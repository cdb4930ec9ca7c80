// Run time against error: the 2-D dam break front against Martin and Moyce (doc/validation.md §3,
// their n² = 2 column, a wide and 2a high, in a tank 6a × 4a) at a/Δx = 20, 40, 80, with the
// signed lead and the wall time of each run.
//   sph_dam_break_convergence [output.csv]
#include <seiche/base/physical_constants.h>
#include <seiche/io/csv_writer.h>
#include <seiche/sph/dam_break_reference.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <chrono>
#include <cmath>
#include <iostream>

using namespace seiche::sph;

int main(int argc, char **argv)
{
  seiche::io::CsvWriter csv(argc > 1 ? argv[1] : "sph_dam_break_convergence.csv",
                            {"particles_per_side", "dx_m", "n_particles", "n_steps",
                             "wall_time_s", "mean_abs_front_error", "max_abs_front_error",
                             "mean_front_error"});
  const double a = martin_moyce_column_width, g = seiche::physical_constants::gravity;
  for (const double per_side : {20., 40., 80.})
    {
      FluidParameters prm;
      prm.particle_spacing = a / per_side;
      prm.speed_of_sound   = 10. * std::sqrt(g * 2. * a);
      RectangularTank tank;
      tank.length          = 6. * a;
      tank.height          = 4. * a;
      const double wall    = -0.5 * tank.length;
      const auto particles = generate_tank_particles<2>(tank, prm, [&](const Eigen::Vector2d &p) {
        return p[0] < wall + a && p[1] < 2. * a;
      });
      WeaklyCompressibleSPH<2> sph(prm);
      sph.add_fluid(particles.fluid_positions, particles.fluid_densities, particles.particle_mass);
      sph.add_wall_body(DynamicBoundaryWall<2>("tank", particles.wall_positions, RigidBodyState()),
                        particles.wall_densities, particles.particle_mass);
      sph.initialize(0.);
      const auto start = std::chrono::steady_clock::now();
      double     mean = 0, worst = 0, lead = 0;
      run_through_martin_moyce(sph, a, wall, g, [&](double, double z, double Z) {
        const double e = std::abs(z - Z);
        mean += e / martin_moyce_T.size();
        lead += (z - Z) / martin_moyce_T.size();
        worst = std::max(worst, e);
      });
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      csv.add_row({per_side, prm.particle_spacing, double(sph.n_particles()),
                   double(sph.n_steps()), seconds, mean, worst, lead});
      std::cout << "a/dx = " << per_side << ": " << sph.n_particles() << " particles, "
                << sph.n_steps() << " steps, " << seconds << " s, mean |dZ| = " << mean
                << ", max |dZ| = " << worst << ", mean dZ = " << lead << std::endl;
    }
}

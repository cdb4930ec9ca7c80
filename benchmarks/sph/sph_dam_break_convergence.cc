// Run time against error: the 2-D dam break front against Martin and Moyce (doc/validation.md §3,
// their n² = 2 column, a wide and 2a high, in a tank 6a × 4a) at a/Δx = 20, 40, 80, with the
// signed lead and the wall time of each run.
//   sph_dam_break_convergence [output.csv]
#include <seiche/io/csv_writer.h>

#include "dam_break_setup.h"

#include <iostream>

using namespace seiche::sph;

int main(int argc, char **argv)
{
  seiche::io::CsvWriter csv(argc > 1 ? argv[1] : "sph_dam_break_convergence.csv",
                            {"particles_per_side", "dx_m", "n_particles", "n_steps",
                             "wall_time_s", "mean_abs_front_error", "max_abs_front_error",
                             "mean_front_error"});
  for (const double per_side : {20., 40., 80.})
    {
      const FluidParameters          prm = test_support::martin_moyce_fluid(per_side);
      const test_support::DamBreakRun r  = test_support::run_martin_moyce(prm, false);
      csv.add_row({per_side, prm.particle_spacing, double(r.n_particles), double(r.n_steps),
                   r.wall_time, r.errors.mean_abs, r.errors.max_abs, r.errors.mean_signed});
      std::cout << "a/dx = " << per_side << ": " << r.n_particles << " particles, " << r.n_steps
                << " steps, " << r.wall_time << " s" << std::endl;
    }
}

// Shared by the dam-break tests and benchmarks: Martin and Moyce's n² = 2 column
// (doc/validation.md §3), a wide and 2a high, against the left wall of a closed tank 6a × 4a,
// run through the table's times.
#pragma once

#include <seiche/base/physical_constants.h>
#include <seiche/sph/dam_break_reference.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "tank_setup.h"

namespace seiche::sph::test_support
{
  struct DamBreakErrors
  {
    double mean_signed = 0; ///< mean Z − Z_table over the table, the lead
    double mean_abs    = 0;
    double max_abs     = 0;
  };

  /// A run through the table and what it cost.
  struct DamBreakRun
  {
    DamBreakErrors errors;
    std::size_t    n_particles = 0, n_fluid_particles = 0;
    unsigned long  n_steps = 0;
    double         simulated_time = 0, wall_time = 0; ///< s; the wall time of the time loop
  };

  /// The fluid of the case: Δx = a / particles_per_width, c0 = 10 √(g 2a), the DBC set
  /// otherwise (the table of benchmarks/sph/README.md, "Dam break").
  inline FluidParameters martin_moyce_fluid(const double particles_per_width)
  {
    const double    a = martin_moyce_column_width, g = physical_constants::gravity;
    FluidParameters prm = FluidParameters::dbc_set();
    prm.particle_spacing = a / particles_per_width;
    prm.speed_of_sound   = 10. * std::sqrt(g * 2. * a);
    return prm;
  }

  inline DamBreakRun run_martin_moyce(const FluidParameters &prm, const bool verbose = true)
  {
    const double    a = martin_moyce_column_width, g = physical_constants::gravity;
    RectangularTank tank;
    tank.length       = 6. * a;
    tank.height       = 4. * a;
    const double wall = -0.5 * tank.length;
    auto sph = make_tank_simulation<2>(prm, tank, [&](const Eigen::Vector2d &p) {
      return p[0] < wall + a && p[1] < 2. * a;
    });
    sph->initialize(0.);
    const double per_width = a / prm.particle_spacing;
    DamBreakRun  r;
    DamBreakErrors &e     = r.errors;
    const auto      start = std::chrono::steady_clock::now();
    run_through_martin_moyce(*sph, a, wall, g, [&](double T, double z, double Z) {
      e.mean_signed += (z - Z) / martin_moyce_T.size();
      e.mean_abs += std::abs(z - Z) / martin_moyce_T.size();
      e.max_abs = std::max(e.max_abs, std::abs(z - Z));
      if (verbose)
        std::cout << "a/dx = " << per_width << "  T = " << T << "  Z = " << z
                  << "  Martin-Moyce " << Z << "  dZ = " << z - Z << "\n";
    });
    r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.n_particles       = sph->n_particles();
    r.n_fluid_particles = sph->n_fluid_particles();
    r.n_steps           = sph->n_steps();
    r.simulated_time    = sph->time();
    std::cout << "a/dx = " << per_width << ": mean dZ = " << e.mean_signed
              << ", mean |dZ| = " << e.mean_abs << ", max |dZ| = " << e.max_abs << std::endl;
    return r;
  }

  inline DamBreakErrors martin_moyce_errors(const double particles_per_width)
  {
    return run_martin_moyce(martin_moyce_fluid(particles_per_width)).errors;
  }
} // namespace seiche::sph::test_support

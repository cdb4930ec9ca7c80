// Shared by the dam-break tests: Martin and Moyce's n² = 2 column (doc/validation.md §3), a wide
// and 2a high, against the left wall of a closed tank 6a × 4a, run through the table's times.
#pragma once

#include <seiche/base/physical_constants.h>
#include <seiche/sph/dam_break_reference.h>

#include <algorithm>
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

  inline DamBreakErrors martin_moyce_errors(const double particles_per_width)
  {
    const double    a = martin_moyce_column_width, g = physical_constants::gravity;
    FluidParameters prm;
    prm.particle_spacing = a / particles_per_width;
    prm.speed_of_sound   = 10. * std::sqrt(g * 2. * a);
    RectangularTank tank;
    tank.length       = 6. * a;
    tank.height       = 4. * a;
    const double wall = -0.5 * tank.length;
    auto sph = make_tank_simulation<2>(prm, tank, [&](const Eigen::Vector2d &p) {
      return p[0] < wall + a && p[1] < 2. * a;
    });
    sph->initialize(0.);
    DamBreakErrors e;
    run_through_martin_moyce(*sph, a, wall, g, [&](double T, double z, double Z) {
      e.mean_signed += (z - Z) / martin_moyce_T.size();
      e.mean_abs += std::abs(z - Z) / martin_moyce_T.size();
      e.max_abs = std::max(e.max_abs, std::abs(z - Z));
      std::cout << "a/dx = " << particles_per_width << "  T = " << T << "  Z = " << z
                << "  Martin-Moyce " << Z << "  dZ = " << z - Z << "\n";
    });
    std::cout << "a/dx = " << particles_per_width << ": mean dZ = " << e.mean_signed
              << ", mean |dZ| = " << e.mean_abs << ", max |dZ| = " << e.max_abs << std::endl;
    return e;
  }
} // namespace seiche::sph::test_support

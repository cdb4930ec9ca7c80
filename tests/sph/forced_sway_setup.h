// Shared by the forced-sway test and the time-step benchmark: the reference tank's 2-D slice,
// swayed x = A sin ω(t − t0) after t0 at rest with the C² ramp over one period, and the forcing
// harmonic of the fluid's horizontal force on the tank after the ramp (two periods) against
// linear theory (doc/validation.md §2, Faltinsen and Timokha 2009).
#pragma once

#include <seiche/sph/linear_sloshing.h>
#include <seiche/sph/prescribed_sway.h>

#include "sph_references.h"
#include "tank_setup.h"

namespace seiche::sph::test_support
{
  struct ForcedSwayForce
  {
    double amplitude = 0; ///< fitted forcing harmonic of Fx (N)
    double linear    = 0; ///< linear theory's, m A ω² × sway_force_amplification (N)
    std::size_t   n_fluid_particles = 0;
    unsigned long n_steps           = 0;
    double        simulated_time    = 0;
  };

  inline ForcedSwayForce forced_sway_force(const FluidParameters &prm, const double A, const double T,
                                           const double t0)
  {
    const double L = reference_length, d = reference_depth, w = 2. * M_PI / T;
    const PrescribedSway sway(A, T, t0, T);
    auto sph = make_tank_simulation<2>(prm, reference_tank(),
                                       [&](const Eigen::Vector2d &p) { return p[1] < d; });
    sph->body(0).set_prescribed_motion([sway](const double time) { return sway.state(time); });
    sph->initialize(0.);
    // Eq. 15 averages of Fx over 10 ms intervals, from the end of the ramp on.
    const double        t_fit = t0 + T, t_end = t0 + 3. * T, dt = 0.01;
    std::vector<double> t, fx;
    sph->advance_to(t_fit);
    for (double time = t_fit + dt; time <= t_end + 1e-9; time += dt)
      {
        sph->reset_wrench_average(0);
        sph->advance_to(time);
        t.push_back(time - 0.5 * dt);
        fx.push_back(sph->averaged_wrench(0).force[0]);
      }
    ForcedSwayForce f;
    // The free mode-1 oscillation the start leaves is fitted beside the forcing harmonic.
    f.amplitude = references::forced_harmonic_amplitude(t, fx, t0, w, linear_sloshing_frequency(1, L, d));
    f.linear    = sway_force_amplification(L, d, w) * prm.reference_density * L * reference_breadth *
               d * A * w * w;
    f.n_fluid_particles = sph->n_fluid_particles();
    f.n_steps           = sph->n_steps();
    f.simulated_time    = sph->time();
    return f;
  }
} // namespace seiche::sph::test_support

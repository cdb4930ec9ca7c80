// Shared by the forced-sway tests and the SPH benchmarks: the reference tank (its 2-D slice, or
// in 3-D the whole tank, reference_breadth broad), swayed x = A sin ω(t − t0) after t0 at rest
// with the C² ramp over one period, the fluid's horizontal force on the tank after the ramp,
// and its forcing harmonic over two periods against linear theory (doc/validation.md §2,
// Faltinsen and Timokha 2009).
#pragma once

#include <seiche/sph/linear_sloshing.h>
#include <seiche/sph/prescribed_sway.h>

#include "sph_references.h"
#include "tank_setup.h"

namespace seiche::sph::test_support
{
  /// The fluid's horizontal force on the swayed tank after the ramp: eq. 15 averages over
  /// intervals of dt, at the intervals' midpoints s = t − t0 (the motion's phase time).
  struct ForcedSwayRecord
  {
    std::vector<double> s, fx;
    std::size_t         n_fluid_particles = 0;
    unsigned long       n_steps           = 0;
    double              simulated_time    = 0;
  };

  /// Sways the reference tank's water (fluid `prm`) as x = A sin ω(t − t0) after t0 at rest,
  /// ramped over one period, and records Fx for `duration` after the ramp. In 2-D the slice's
  /// force is per prm.breadth; in 3-D it is the whole tank's.
  template <int dim = 2>
  ForcedSwayRecord forced_sway_record(const FluidParameters &prm, const double A, const double T,
                                      const double t0, const double duration,
                                      const double dt = 0.01)
  {
    const PrescribedSway sway(A, T, t0, T);
    auto sph = make_tank_simulation<dim>(prm, reference_tank(),
                                         [&](const Eigen::Matrix<double, dim, 1> &p) {
                                           return p[dim - 1] < reference_depth;
                                         });
    sph->body(0).set_prescribed_motion([sway](const double time) { return sway.state(time); });
    sph->initialize(0.);
    const double     t_fit = t0 + T;
    ForcedSwayRecord r;
    sph->advance_to(t_fit);
    for (int k = 1; t_fit + k * dt <= t_fit + duration + 1e-9; ++k)
      {
        sph->reset_wrench_average(0);
        sph->advance_to(t_fit + k * dt);
        r.s.push_back(t_fit + (k - 0.5) * dt - t0);
        r.fx.push_back(sph->averaged_wrench(0).force[0]);
      }
    r.n_fluid_particles = sph->n_fluid_particles();
    r.n_steps           = sph->n_steps();
    r.simulated_time    = sph->time();
    return r;
  }

  struct ForcedSwayForce
  {
    double amplitude = 0; ///< fitted forcing harmonic of Fx (N)
    double linear    = 0; ///< linear theory's, m A ω² × sway_force_amplification (N)
    std::size_t   n_fluid_particles = 0;
    unsigned long n_steps           = 0;
    double        simulated_time    = 0;
  };

  /// The forcing harmonic over two periods after the ramp against linear theory.
  template <int dim = 2>
  ForcedSwayForce forced_sway_force(const FluidParameters &prm, const double A, const double T,
                                    const double t0)
  {
    const double L = reference_length, d = reference_depth, w = 2. * M_PI / T;
    const ForcedSwayRecord r = forced_sway_record<dim>(prm, A, T, t0, 2. * T);
    ForcedSwayForce f;
    // The free mode-1 oscillation the start leaves is fitted beside the forcing harmonic.
    f.amplitude = references::forced_harmonic_amplitude(r.s, r.fx, 0., w, linear_sloshing_frequency(1, L, d));
    f.linear    = sway_force_amplification(L, d, w) * prm.reference_density * L * reference_breadth *
               d * A * w * w;
    f.n_fluid_particles = r.n_fluid_particles;
    f.n_steps           = r.n_steps;
    f.simulated_time    = r.simulated_time;
    return f;
  }
} // namespace seiche::sph::test_support

// Multirate co-simulation of the fluid (SPH) and the multibody system (paper §3.2, Fig. 8).
// Per exchange window [t_n, t_n + H], H = k Δt_mbd:
//   1. the fluid wrench W_{n−1} averaged over the previous window acts, constant, on the tank;
//   2. the multibody system takes its k steps; after each, the tank's pose and (secant)
//      velocity go to the fluid's wall body;
//   3. the fluid takes its own sub-steps Δt^m up to the end of that multibody step;
//   4. W_n = Σ F^m Δt^m / Σ Δt^m over the window (eq. 15, the fluid's force and moment on the
//      walls, eq. 12–14) is handed back for the next window.
// The explicit scheme lags the fluid force by one window H. The iterated scheme repeats the
// window from its start, the wrench relaxed by Aitken's method, until the wrench that acted
// equals the one returned (no lag; stable below the explicit scheme's critical mass ratio).
// The run starts from rest: the fluid settles in the tank held still, then the multibody system
// is brought to static equilibrium under the settled (hydrostatic) wrench, which is also the
// first exchanged force, so no step in the load hits the rig at t = 0.
#pragma once

#include <seiche/coupling/aitken_relaxation.h>
#include <seiche/coupling/coupled_body.h>
#include <seiche/coupling/coupling_settings.h>
#include <seiche/mbd/generalized_alpha_integrator.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <functional>

namespace seiche::coupling
{
  /// What one accepted window did.
  struct WindowReport
  {
    double      begin = 0, end = 0;
    unsigned    iterations = 1; ///< passes (1 for the explicit scheme)
    /// |W_out − W_in| / |W_out| of the last pass: for the explicit scheme the change of the
    /// exchanged wrench over one window (what the lag leaves out), for the iterated one the
    /// remaining fixed-point residual.
    double      residual = 0;
    bool        converged = true;
    sph::Wrench applied;  ///< what acted on the body during the window
    sph::Wrench returned; ///< the fluid's eq. 15 average over the window
  };

  /// Callbacks into the scene. `begin_pass`: a pass of the window starts (the iterated scheme
  /// discards what the previous pass sampled); `multibody_step(t)`: both sides are at t after a
  /// multibody step of the current pass; `window_accepted`: the window is final.
  struct CouplingObserver
  {
    std::function<void()>                    begin_pass;
    std::function<void(double)>              multibody_step;
    std::function<void(const WindowReport &)> window_accepted;
  };

  template <int dim>
  class CoSimulationDriver
  {
  public:
    /// `wall_body`: the index of the tank's wall body in `fluid`, placed at the frame's pose.
    /// The settings are validated here, before any work.
    CoSimulationDriver(sph::WeaklyCompressibleSPH<dim> &fluid, unsigned wall_body,
                       mbd::MultibodySystem &system, mbd::GeneralizedAlphaIntegrator &integrator,
                       const CoupledBody &body, const CouplingSettings &settings);

    /// Settle the fluid from −settling_time to 0 with the tank held at its current pose, put
    /// the multibody system in static equilibrium under the settled wrench and initialise the
    /// integrator at t = 0. Returns that hydrostatic wrench. after_step (if set) is called
    /// after each SPH step of the settling, e.g. for a progress display.
    sph::Wrench start(const std::function<void()> &after_step = {});

    /// One exchange window.
    const WindowReport &advance_window(const CouplingObserver &observer = {});

    /// Windows until `t_end` (rounded up to whole windows).
    void run_until(double t_end, const CouplingObserver &observer = {});

    double time() const { return integrator.time(); }
    const CouplingSettings &settings() const { return config; }
    const WindowReport     &last_window() const { return report; }
    const sph::Wrench      &hydrostatic_wrench() const { return hydrostatic; }
    /// Largest window residual, iterations over all windows, windows not converged.
    double   max_residual() const { return worst_residual; }
    unsigned total_iterations() const { return iterations; }
    unsigned n_windows() const { return windows; }
    unsigned n_unconverged_windows() const { return unconverged; }

  private:
    sph::Wrench     pass(const sph::Wrench &applied, const CouplingObserver &observer);
    Eigen::VectorXd to_vector(const sph::Wrench &w) const;
    sph::Wrench     from_vector(const Eigen::VectorXd &v) const;

    sph::WeaklyCompressibleSPH<dim>  &fluid;
    unsigned                          wall;
    mbd::MultibodySystem             &system;
    mbd::GeneralizedAlphaIntegrator  &integrator;
    CoupledBody                       body;
    CouplingSettings                  config;
    AitkenRelaxation                  aitken;
    sph::Wrench                       hydrostatic, previous, before_previous;
    WindowReport                      report;
    double                            worst_residual = 0;
    unsigned                          iterations = 0, windows = 0, unconverged = 0;
    bool                              started = false;
  };
} // namespace seiche::coupling

// How the fluid and the multibody system are coupled (paper §3.2, Fig. 8): the multibody step
// Δt_mbd, the exchange interval H (a whole number of multibody steps; the paper exchanges every
// step), the scheme, and the settling of the fluid before t = 0.
#pragma once

namespace seiche::coupling
{
  enum class CouplingScheme
  {
    /// The paper's sequential scheme (Fig. 8, steps 1–4): the fluid wrench averaged over one
    /// window (eq. 15) acts, constant, on the body during the next; the force lags one window.
    explicit_staggered,
    /// Beyond the paper: each window is repeated until the wrench that acted on the body equals
    /// the one the fluid returns (block Gauss–Seidel with Aitken relaxation); no lag.
    iterated
  };

  struct CouplingSettings
  {
    double         multibody_time_step = 1e-3; ///< Δt_mbd (s)
    double         exchange_interval   = 1e-3; ///< H (s), a multiple of Δt_mbd
    CouplingScheme scheme              = CouplingScheme::explicit_staggered;

    /// Iterated scheme: at most this many passes per window, converged when the relative
    /// residual of the exchanged wrench |W_out − W_in| / |W_out| is below `tolerance`.
    unsigned max_iterations     = 30;
    double   tolerance          = 1e-3;
    double   initial_relaxation = 0.5; ///< Aitken's first factor
    /// Moments enter the residual divided by this length (m), so both parts weigh alike.
    double moment_length = 1.0;

    /// The fluid settles this long in the tank held at rest before t = 0 (s); the eq. 15
    /// average over the last `settling_average` seconds is the hydrostatic wrench the rig is
    /// equilibrated under and the first exchanged force.
    double settling_time    = 0.5;
    double settling_average = 0.1;

    /// H / Δt_mbd, after validate().
    unsigned steps_per_exchange() const;
    /// The delay of the fluid force the explicit scheme introduces (one window), 0 iterated.
    double lag() const;

    /// Throws std::invalid_argument naming the entry (as in the .prm's `Coupling` section).
    void validate() const;
  };
} // namespace seiche::coupling

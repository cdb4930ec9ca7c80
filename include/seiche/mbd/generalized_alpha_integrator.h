// Generalized-α time integration of the index-3 DAE of paper eq. 11 on the Lie group of the
// body configurations (Chung and Hulbert 1993; Arnold and Brüls 2007; Brüls, Cardona and
// Arnold 2012). HHT-α (Hilber, Hughes and Taylor 1977) is the special case α_m = 0; here the
// spectral radius at infinite frequency ρ∞ sets all parameters:
//   α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ + α_f − α_m, β = ¼(γ + ½)²,
// second-order accurate and unconditionally stable; ρ∞ = 1 is non-dissipative (energy is
// conserved for linear systems), ρ∞ < 1 damps the stiff bushing and elastic modes. Each step
// solves the equations of motion and Φ(q_{n+1}) = 0 by Newton on the sparse KKT system
//   [M + γ′C + β′K  Φ_qᵀ; Φ_q  0] [Δẇ; Δλ] = −[M ẇ − Q + Φ_qᵀλ; Φ/β′],
// the constraint rows scaled by 1/β′ (Negrut, Rampalli, Ottarsson and Sajdak 2007) so the
// matrix stays well conditioned at small steps. The Jacobian is kept over iterations and steps
// while Newton contracts well (modified Newton) and refreshed when it does not.
#pragma once

#include <seiche/mbd/kkt_solver.h>
#include <seiche/mbd/multibody_system.h>

namespace seiche::mbd
{
  struct IntegratorSettings
  {
    double   time_step          = 1e-3; ///< s
    double   rho_infinity       = 0.8;  ///< spectral radius at infinite frequency, [0, 1]
    unsigned max_iterations     = 25;
    double   tolerance          = 1e-11; ///< on the configuration correction (m, rad, modal)
    bool     reuse_jacobian     = true;  ///< modified Newton across iterations and steps

    void check() const;
  };

  struct StepReport
  {
    unsigned iterations          = 0;
    bool     refactorized        = false;
    double   correction          = 0; ///< last configuration correction
    double   constraint_violation = 0; ///< max |Φ| at the last Newton iterate of the step
  };

  /// Everything a step reads and writes: the bodies' configurations, velocities, accelerations
  /// and generalized-α auxiliary variables, the multipliers and the time. Iterated
  /// co-simulation returns to it to repeat a coupling window.
  struct IntegratorCheckpoint
  {
    double                         time = 0;
    std::vector<BodyConfiguration> configurations;
    Eigen::VectorXd                velocity, acceleration, pseudo_acceleration, lambda;
  };

  class GeneralizedAlphaIntegrator
  {
  public:
    GeneralizedAlphaIntegrator(MultibodySystem &system, const IntegratorSettings &settings);

    /// Number the unknowns, check the constraints for redundancy and compute consistent
    /// accelerations at time t₀ (the system must be at rest or moving consistently).
    void initialize(double t0);

    /// One step of the fixed size; throws std::runtime_error with the time when Newton fails.
    void step();

    /// The state after the last step, and the return to such a state.
    IntegratorCheckpoint checkpoint() const;
    void                 restore(const IntegratorCheckpoint &state);

    double                    time() const { return t; }
    const StepReport         &last_step() const { return report; }
    const IntegratorSettings &settings() const { return config; }
    const Eigen::VectorXd    &lagrange_multipliers() const { return lambda; }
    unsigned n_factorizations() const { return kkt.n_factorizations(); }

  private:
    bool try_step(bool fresh_jacobian_each_iteration);
    bool refactor(double time, double k_factor, double c_factor);

    MultibodySystem   &sys;
    IntegratorSettings config;
    double             alpha_m, alpha_f, gamma, beta;
    double             t = 0;
    bool               initialized = false;
    bool               jacobian_valid = false;

    KktSolver                           kkt;
    std::vector<Eigen::Triplet<double>> mass_triplets;
    Eigen::VectorXd                     lambda;
    StepReport                          report;
  };
} // namespace seiche::mbd

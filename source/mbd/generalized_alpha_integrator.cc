#include <seiche/mbd/generalized_alpha_integrator.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace seiche::mbd
{
  void IntegratorSettings::check() const
  {
    if (!(time_step > 0))
      throw std::invalid_argument("integrator: time step must be > 0");
    if (!(rho_infinity >= 0 && rho_infinity <= 1))
      throw std::invalid_argument("integrator: rho_infinity must lie in [0, 1]");
    if (max_iterations < 1)
      throw std::invalid_argument("integrator: max_iterations must be >= 1");
    if (!(tolerance > 0))
      throw std::invalid_argument("integrator: tolerance must be > 0");
  }

  GeneralizedAlphaIntegrator::GeneralizedAlphaIntegrator(MultibodySystem          &system,
                                                         const IntegratorSettings &settings)
    : sys(system)
    , config(settings)
  {
    config.check();
    const double r = config.rho_infinity;
    alpha_m        = (2 * r - 1) / (r + 1);
    alpha_f        = r / (r + 1);
    gamma          = 0.5 + alpha_f - alpha_m;
    beta           = 0.25 * (gamma + 0.5) * (gamma + 0.5);
  }

  namespace
  {
    Eigen::VectorXd multiply_mass(const MultibodySystem &sys, const Eigen::VectorXd &x)
    {
      Eigen::VectorXd y(x.size());
      for (const auto &b : sys.bodies())
        if (!b->is_fixed())
          y.segment(b->first_dof(), b->n_velocities()) =
            b->mass_matrix() * x.segment(b->first_dof(), b->n_velocities());
      return y;
    }
  } // namespace

  void GeneralizedAlphaIntegrator::initialize(const double t0)
  {
    sys.number_unknowns();
    sys.check_constraint_rank(t0);
    const unsigned n = sys.n_unknowns();
    const unsigned m = sys.n_equations();
    mass_triplets.clear();
    sys.assemble_mass(mass_triplets);

    // Consistent accelerations at rest (paper eq. 11 with θ = 0): [M Φ_qᵀ; Φ_q 0][ẇ; λ] = [Q; 0].
    ForceAssembly fa(n, 0, 0, false);
    sys.assemble_forces(t0, fa);
    ConstraintAssembly ca(m);
    sys.assemble_constraints(t0, ca);
    if (!kkt.factorize(n, m, mass_triplets, ca.triplets))
      throw std::runtime_error(
        "integrator: the KKT matrix at t = " + std::to_string(t0) +
        " s is singular (a body without mass and without constraints, or redundant joints)");
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
    rhs.head(n)         = fa.force;
    const Eigen::VectorXd x = kkt.solve(rhs);
    sys.scatter(&Body::acceleration, x.head(n));
    sys.scatter(&Body::pseudo_acceleration, x.head(n));
    lambda         = x.tail(m);
    t              = t0;
    jacobian_valid = false;
    initialized    = true;
  }

  bool GeneralizedAlphaIntegrator::refactor(const double time, const double k_factor,
                                            const double c_factor)
  {
    const unsigned n = sys.n_unknowns();
    ForceAssembly  fa(n, k_factor, c_factor, true);
    sys.assemble_forces(time, fa);
    ConstraintAssembly ca(sys.n_equations());
    sys.assemble_constraints(time, ca);
    fa.triplets.insert(fa.triplets.end(), mass_triplets.begin(), mass_triplets.end());
    return kkt.factorize(n, sys.n_equations(), fa.triplets, ca.triplets);
  }

  bool GeneralizedAlphaIntegrator::try_step(const bool fresh_jacobian_each_iteration)
  {
    const unsigned n  = sys.n_unknowns();
    const unsigned m  = sys.n_equations();
    const double   h  = config.time_step;
    const double   t1 = t + h;
    const double   ratio = (1 - alpha_f) / (1 - alpha_m); // ∂a_{n+1}/∂ẇ_{n+1}
    const double   beta_p  = beta * h * h * ratio;
    const double   gamma_p = gamma * h * ratio;

    const auto            start = sys.configurations();
    const Eigen::VectorXd w_n   = sys.gather(&Body::velocity);
    const Eigen::VectorXd wd_n  = sys.gather(&Body::acceleration);
    const Eigen::VectorXd a_n   = sys.gather(&Body::pseudo_acceleration);

    Eigen::VectorXd wd  = wd_n;
    Eigen::VectorXd lam = lambda;
    Eigen::VectorXd a1, w1;

    // Newmark relations of the generalized-α method in the Lie algebra.
    const auto update_state = [&]() {
      a1 = (alpha_f * wd_n + (1 - alpha_f) * wd - alpha_m * a_n) / (1 - alpha_m);
      w1 = w_n + h * ((1 - gamma) * a_n + gamma * a1);
      const Eigen::VectorXd dq = h * w_n + h * h * ((0.5 - beta) * a_n + beta * a1);
      sys.set_configurations(start, dq);
      sys.scatter(&Body::velocity, w1);
    };

    double previous  = std::numeric_limits<double>::infinity();
    double violation = 0;
    bool   refreshed = false;
    for (unsigned it = 1; it <= config.max_iterations; ++it)
      {
        update_state();
        if (fresh_jacobian_each_iteration || !config.reuse_jacobian || !jacobian_valid)
          {
            if (!refactor(t1, beta_p, gamma_p))
              throw std::runtime_error("integrator: singular KKT matrix at t = " +
                                       std::to_string(t1) + " s");
            jacobian_valid = true;
            refreshed      = true;
          }
        ForceAssembly fa(n, 0, 0, false);
        sys.assemble_forces(t1, fa);
        ConstraintAssembly ca(m, false, &lam, n);
        sys.assemble_constraints(t1, ca);
        violation = m ? ca.residual.lpNorm<Eigen::Infinity>() : 0.0;

        Eigen::VectorXd rhs(n + m);
        rhs.head(n) = -(multiply_mass(sys, wd) - fa.force + ca.jacobian_transpose_lambda);
        rhs.tail(m) = -ca.residual / beta_p;
        const Eigen::VectorXd x = kkt.solve(rhs);
        wd += x.head(n);
        lam += x.tail(m);

        const double correction = beta_p * x.head(n).lpNorm<Eigen::Infinity>();
        report.correction       = correction;
        if (!std::isfinite(correction))
          break;
        if (correction <= config.tolerance)
          {
            update_state();
            sys.scatter(&Body::acceleration, wd);
            sys.scatter(&Body::pseudo_acceleration, a1);
            lambda                      = lam;
            t                           = t1;
            report.iterations           = it;
            report.refactorized         = refreshed;
            report.constraint_violation = violation;
            return true;
          }
        // Slow contraction: the kept Jacobian is stale (Φ_q turns with the bodies), refresh it.
        if (correction > 0.1 * previous)
          jacobian_valid = false;
        previous = correction;
      }

    sys.set_configurations(start, Eigen::VectorXd::Zero(n));
    sys.scatter(&Body::velocity, w_n);
    jacobian_valid = false;
    return false;
  }

  void GeneralizedAlphaIntegrator::step()
  {
    if (!initialized)
      throw std::logic_error("integrator: initialize() must be called before step()");
    if (try_step(false) || try_step(true))
      return;
    std::ostringstream msg;
    msg << "integrator: Newton iteration did not converge at t = " << t + config.time_step
        << " s (step " << config.time_step << " s, " << config.max_iterations
        << " iterations, last correction " << report.correction
        << "); the time step is too large for the stiffest element (bushings, elastic modes)";
    throw std::runtime_error(msg.str());
  }

  IntegratorCheckpoint GeneralizedAlphaIntegrator::checkpoint() const
  {
    IntegratorCheckpoint c;
    c.time                = t;
    c.configurations      = sys.configurations();
    c.velocity            = sys.gather(&Body::velocity);
    c.acceleration        = sys.gather(&Body::acceleration);
    c.pseudo_acceleration = sys.gather(&Body::pseudo_acceleration);
    c.lambda              = lambda;
    return c;
  }

  void GeneralizedAlphaIntegrator::restore(const IntegratorCheckpoint &c)
  {
    if (!initialized)
      throw std::logic_error("integrator: initialize() must be called before restore()");
    sys.set_configurations(c.configurations, Eigen::VectorXd::Zero(sys.n_unknowns()));
    sys.scatter(&Body::velocity, c.velocity);
    sys.scatter(&Body::acceleration, c.acceleration);
    sys.scatter(&Body::pseudo_acceleration, c.pseudo_acceleration);
    lambda = c.lambda;
    t      = c.time;
  }
} // namespace seiche::mbd

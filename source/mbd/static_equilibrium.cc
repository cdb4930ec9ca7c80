#include <seiche/mbd/kkt_solver.h>
#include <seiche/mbd/static_equilibrium.h>

#include <sstream>
#include <stdexcept>

namespace seiche::mbd
{
  StaticReport solve_static_equilibrium(MultibodySystem &system, const double time,
                                        const StaticSettings &settings)
  {
    system.number_unknowns();
    system.check_constraint_rank(time);
    const unsigned n = system.n_unknowns();
    const unsigned m = system.n_equations();
    system.scatter(&Body::velocity, Eigen::VectorXd::Zero(n));
    system.scatter(&Body::acceleration, Eigen::VectorXd::Zero(n));
    system.scatter(&Body::pseudo_acceleration, Eigen::VectorXd::Zero(n));

    KktSolver       kkt;
    StaticReport    report;
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
    for (unsigned it = 1; it <= settings.max_iterations; ++it)
      {
        ForceAssembly fa(n, 1.0, 0.0, true);
        system.assemble_forces(time, fa);
        ConstraintAssembly ca(m);
        system.assemble_constraints(time, ca);
        if (!kkt.factorize(n, m, fa.triplets, ca.triplets))
          throw std::runtime_error("static equilibrium: singular stiffness at t = " +
                                   std::to_string(time) +
                                   " s; a body is held neither by joints nor by force elements "
                                   "(a mechanism has no static equilibrium here)");
        Eigen::VectorXd rhs(n + m);
        rhs.head(n) = fa.force;
        for (const auto &t : ca.triplets)
          rhs(t.col()) -= t.value() * lambda(t.row());
        rhs.tail(m) = -ca.residual;
        const Eigen::VectorXd x = kkt.solve(rhs);
        system.set_configurations(system.configurations(), x.head(n));
        lambda += x.tail(m);
        report.iterations = it;
        report.correction = x.head(n).lpNorm<Eigen::Infinity>();
        if (!std::isfinite(report.correction))
          break;
        if (report.correction <= settings.tolerance)
          {
            report.lagrange_multipliers = lambda;
            return report;
          }
      }
    std::ostringstream msg;
    msg << "static equilibrium: Newton did not converge at t = " << time << " s after "
        << report.iterations << " iterations (last correction " << report.correction << ")";
    throw std::runtime_error(msg.str());
  }
} // namespace seiche::mbd

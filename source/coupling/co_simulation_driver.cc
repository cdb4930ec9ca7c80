#include <seiche/coupling/co_simulation_driver.h>
#include <seiche/mbd/static_equilibrium.h>

#include <cmath>
#include <stdexcept>

namespace seiche::coupling
{
  template <int dim>
  CoSimulationDriver<dim>::CoSimulationDriver(sph::WeaklyCompressibleSPH<dim> &fluid,
                                              const unsigned                   wall_body,
                                              mbd::MultibodySystem            &system,
                                              mbd::GeneralizedAlphaIntegrator &integrator,
                                              const CoupledBody               &body,
                                              const CouplingSettings          &settings)
    : fluid(fluid)
    , wall(wall_body)
    , system(system)
    , integrator(integrator)
    , body(body)
    , config(settings)
    , aitken(settings.initial_relaxation)
  {
    config.validate();
    if (wall_body >= fluid.n_bodies())
      throw std::invalid_argument("co-simulation: the fluid has no wall body " +
                                  std::to_string(wall_body));
    if (std::abs(integrator.settings().time_step - config.multibody_time_step) >
        1e-12 * config.multibody_time_step)
      throw std::invalid_argument("co-simulation: the integrator's time step differs from "
                                  "'Coupling/Multibody time step'");
  }

  template <int dim>
  sph::Wrench CoSimulationDriver<dim>::start(const std::function<void()> &after_step)
  {
    sph::RigidBodyState rest = body.state();
    rest.velocity.setZero();
    rest.angular_velocity.setZero();
    fluid.set_body_state(wall, rest);
    fluid.initialize(-config.settling_time);
    fluid.set_body_state(wall, rest);
    fluid.advance_to(-config.settling_average, after_step);
    fluid.reset_wrench_average(wall);
    fluid.advance_to(0., after_step);
    hydrostatic = fluid.averaged_wrench(wall);
    fluid.reset_wrench_average(wall);

    body.apply(hydrostatic);
    mbd::solve_static_equilibrium(system, 0.);
    integrator.initialize(0.);
    // The equilibrium moved the tank by the compliance of the cells (micrometres).
    sph::RigidBodyState settled = body.state();
    settled.velocity.setZero();
    settled.angular_velocity.setZero();
    fluid.set_body_state(wall, settled);

    previous = before_previous = hydrostatic;
    started                    = true;
    return hydrostatic;
  }

  template <int dim>
  sph::Wrench CoSimulationDriver<dim>::pass(const sph::Wrench     &applied,
                                            const CouplingObserver &observer)
  {
    if (observer.begin_pass)
      observer.begin_pass();
    body.apply(applied);
    fluid.reset_wrench_average(wall);
    const unsigned k = config.steps_per_exchange();
    for (unsigned j = 0; j < k; ++j)
      {
        const sph::RigidBodyState s0 = body.state();
        const double              t0 = integrator.time();
        integrator.step();
        const double t1 = integrator.time();
        fluid.set_body_state(wall, secant_state(s0, body.state(), t1 - t0));
        fluid.advance_to(t1);
        if (observer.multibody_step)
          observer.multibody_step(t1);
      }
    return fluid.averaged_wrench(wall);
  }

  template <int dim>
  Eigen::VectorXd CoSimulationDriver<dim>::to_vector(const sph::Wrench &w) const
  {
    Eigen::VectorXd v(6);
    v << w.force, w.moment / config.moment_length;
    return v;
  }

  template <int dim>
  sph::Wrench CoSimulationDriver<dim>::from_vector(const Eigen::VectorXd &v) const
  {
    sph::Wrench w;
    w.force  = v.head<3>();
    w.moment = v.tail<3>() * config.moment_length;
    return w;
  }

  template <int dim>
  const WindowReport &CoSimulationDriver<dim>::advance_window(const CouplingObserver &observer)
  {
    if (!started)
      throw std::logic_error("co-simulation: call start() first");
    if (std::abs(fluid.time() - integrator.time()) > 1e-9)
      throw std::logic_error("co-simulation: fluid and multibody clocks differ");
    report       = WindowReport();
    report.begin = integrator.time();

    const auto relative = [this](const sph::Wrench &in, const sph::Wrench &out) {
      const Eigen::VectorXd o = to_vector(out);
      return (o - to_vector(in)).norm() / std::max(o.norm(), 1e-12);
    };

    if (config.scheme == CouplingScheme::explicit_staggered)
      {
        report.applied  = previous;
        report.returned = pass(previous, observer);
        report.residual = relative(report.applied, report.returned);
      }
    else
      {
        const mbd::IntegratorCheckpoint       mbd_start   = integrator.checkpoint();
        const sph::WeaklyCompressibleSPH<dim> fluid_start = fluid;
        // Linear extrapolation of the last two windows as the first guess.
        Eigen::VectorXd x = 2. * to_vector(previous) - to_vector(before_previous);
        aitken.reset();
        report.converged = false;
        for (unsigned it = 1; it <= config.max_iterations; ++it)
          {
            if (it > 1)
              {
                integrator.restore(mbd_start);
                fluid = fluid_start;
              }
            report.applied    = from_vector(x);
            report.returned   = pass(report.applied, observer);
            report.iterations = it;
            report.residual   = relative(report.applied, report.returned);
            if (report.residual <= config.tolerance)
              {
                report.converged = true;
                break;
              }
            if (it < config.max_iterations)
              x = aitken.next(x, to_vector(report.returned) - x);
          }
        // The last pass stands; what it missed is in the residual and the unconverged count.
      }

    before_previous = previous;
    previous        = report.returned;
    report.end      = integrator.time();
    worst_residual  = std::max(worst_residual, report.residual);
    iterations += report.iterations;
    ++windows;
    if (!report.converged)
      ++unconverged;
    if (observer.window_accepted)
      observer.window_accepted(report);
    return report;
  }

  template <int dim>
  void CoSimulationDriver<dim>::run_until(const double t_end, const CouplingObserver &observer)
  {
    while (integrator.time() < t_end - 1e-9 * config.multibody_time_step)
      advance_window(observer);
  }

  template class CoSimulationDriver<2>;
  template class CoSimulationDriver<3>;
} // namespace seiche::coupling

#include <seiche/base/physical_constants.h>
#include <seiche/base/roll_pitch_yaw.h>
#include <seiche/io/progress_display.h>
#include <seiche/mbd/static_equilibrium.h>
#include <seiche/rig/rig_run.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace seiche::rig
{
  void MotionSchedule::validate() const
  {
    if (!(period > 0))
      throw std::invalid_argument("Motion/Period: expected a period > 0 s");
    if (!(rest >= 0))
      throw std::invalid_argument("Motion/Rest time: expected a time >= 0 s");
    if (!(ramp_periods >= 0))
      throw std::invalid_argument("Motion/Ramp periods: expected a number >= 0");
    if (!(n_periods > 0))
      throw std::invalid_argument("Motion/Periods: expected a number of periods > 0");
  }

  void sample_platform(const PlatformRig &rig, const mbd::MultibodySystem &system,
                       const mbd::GeneralizedAlphaIntegrator &integrator, RigSample &s)
  {
    const mbd::StewartPlatform &platform = rig.platform();
    const Eigen::Matrix3d       R        = platform.pose().orientation.toRotationMatrix();
    s.plate_position       = platform.top_plate().configuration.position;
    s.plate_roll_pitch_yaw = roll_pitch_yaw(R);
    s.leg_lengths          = platform.leg_lengths();
    s.actuator_forces      = platform.actuator_forces(system, integrator.lagrange_multipliers());
    s.energy               = system.energy().total();
    s.constraint_violation = integrator.last_step().constraint_violation;
    s.newton_iterations    = integrator.last_step().iterations;
  }

  double motion_sample_step(const MotionSchedule &schedule)
  {
    return std::min(0.01, 0.01 * schedule.period);
  }

  std::vector<mbd::PoseOffset> check_motion_reachable(const RigParameters       &rig,
                                                      const mbd::PlatformMotion &motion,
                                                      const MotionSchedule      &schedule)
  {
    return mbd::check_motion_reachable(rig.platform.geometry, motion, schedule.end_time(),
                                       motion_sample_step(schedule));
  }

  RunResult run_solid(const RigRunSettings &settings, RigObserver *observer)
  {
    const auto start = std::chrono::steady_clock::now();
    if (!settings.rig.with_cargo)
      throw std::invalid_argument("rig::run_solid: the solid-filler run needs the cargo block");
    settings.schedule.validate();

    mbd::MultibodySystem system;
    PlatformRig          rig(system, settings.rig, settings.motion);
    mbd::solve_static_equilibrium(system, 0.0);
    mbd::GeneralizedAlphaIntegrator integrator(system, settings.integrator);
    integrator.initialize(0.0);

    CellMonitor monitor(rig, settings.stress_model, settings.schedule.steady_start());
    const auto  record = [&](const double t) {
      RigSample s = monitor.sample(t);
      sample_platform(rig, system, integrator, s);
      monitor.commit(s);
      if (observer)
        {
          observer->sample(s);
          observer->state(t, system);
        }
    };
    record(0.0);

    const double        h     = settings.integrator.time_step;
    const double        t_end = settings.schedule.end_time();
    io::ProgressDisplay progress(settings.label, 0.0, t_end);
    unsigned long       steps = 0;
    while (integrator.time() < t_end - 0.5 * h)
      {
        integrator.step();
        record(integrator.time());
        progress.update(integrator.time(), ++steps, h);
      }
    progress.finish(integrator.time(), steps);
    if (observer)
      observer->finish();

    RunResult r       = monitor.result(settings.schedule.steady_duration());
    r.static_axial    = -0.25 * rig.supported_mass() * physical_constants::gravity;
    r.multibody_steps = steps;
    r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
} // namespace seiche::rig

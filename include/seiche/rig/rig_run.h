// The platform runs of a rig study: the solid-filler run and the settings both runs share.
// The rig module reads no .prm and writes no file: what a run produces goes out through a
// RigObserver, which the scenes implement to write CSV and VTU files.
#pragma once

#include <seiche/mbd/generalized_alpha_integrator.h>
#include <seiche/mbd/platform_motion.h>
#include <seiche/rig/cell_monitor.h>
#include <seiche/rig/platform_rig.h>

#include <memory>
#include <string>

namespace seiche::rig
{
  /// The time line of a run: at rest until t₀, a C² amplitude ramp over `ramp_periods`
  /// periods, then `n_periods` full periods. Peak times are reported as (t − t₀)/T.
  struct MotionSchedule
  {
    double rest         = 1.0;
    double period       = 1.12;
    double ramp_periods = 1.0;
    double n_periods    = 5;

    double steady_start() const { return rest + ramp_periods * period; }
    double end_time() const { return rest + (ramp_periods + n_periods) * period; }
    double steady_duration() const { return n_periods * period; }
    double over_period(const double t) const { return (t - rest) / period; }
    /// Throws std::invalid_argument naming the entry unless the schedule is usable.
    void validate() const;
  };

  /// What a run of the rig needs besides the fluid: the rig, the platform's motion, the
  /// stress model of rigid cells and the multibody integrator.
  struct RigRunSettings
  {
    RigParameters                              rig;
    std::shared_ptr<const mbd::PlatformMotion> motion;
    MotionSchedule                             schedule;
    InfluenceStressModel                       stress_model;
    mbd::IntegratorSettings                    integrator;
    std::string                                label = "platform"; ///< for the progress line
  };

  /// Receives what a run produces. `sample`: a committed multibody step (time order, the
  /// start state at t = 0 first); `state`: the multibody state is final at time t (after each
  /// step of the solid run, at each accepted window of the coupled run); `finish`: the run
  /// ended, also when it stopped early, so what was written stays readable.
  class RigObserver
  {
  public:
    virtual ~RigObserver() = default;
    virtual void sample(const RigSample &) {}
    virtual void state(double /*t*/, const mbd::MultibodySystem &) {}
    virtual void finish() {}
  };

  /// The platform's part of a sample: top-plate pose, leg lengths and forces, energy, the
  /// integrator's last step.
  void sample_platform(const PlatformRig &rig, const mbd::MultibodySystem &system,
                       const mbd::GeneralizedAlphaIntegrator &integrator, RigSample &s);

  /// The step at which a motion is sampled for the checks before a run: min(0.01 s, T/100).
  double motion_sample_step(const MotionSchedule &schedule);

  /// Check before any work that the platform reaches every pose of the motion up to the end
  /// of the schedule (legs within their stroke), sampled every motion_sample_step(schedule);
  /// returns the sampled offsets of the top plate from home, the poses the tank takes.
  std::vector<mbd::PoseOffset> check_motion_reachable(const RigParameters        &rig,
                                                      const mbd::PlatformMotion  &motion,
                                                      const MotionSchedule       &schedule);

  /// The paper's solid case: the rig with its cargo block (`settings.rig.with_cargo`), from
  /// static equilibrium, integrated to the end of the schedule.
  RunResult run_solid(const RigRunSettings &settings, RigObserver *observer = nullptr);
} // namespace seiche::rig

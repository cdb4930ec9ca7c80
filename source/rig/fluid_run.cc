#include <seiche/base/physical_constants.h>
#include <seiche/base/roll_pitch_yaw.h>
#include <seiche/sph/tank_fluid.h>
#include <seiche/io/progress_display.h>
#include <seiche/mbd/static_equilibrium.h>
#include <seiche/rig/fluid_run.h>
#include <seiche/sph/probes.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seiche::rig
{
  RigRunSettings FluidRunSettings::solid_filler() const
  {
    RigRunSettings s        = rig;
    s.rig.with_cargo        = true;
    s.rig.fill_depth        = depth();
    s.rig.cargo_density     = fluid.reference_density;
    s.integrator.time_step  = coupling.multibody_time_step;
    s.label                 = "platform, solid filler (comparison)";
    return s;
  }

  template <int dim>
  double wall_thickness(const sph::RectangularTank &tank, const sph::FluidParameters &fluid)
  {
    return sph::wall_layer_count<dim>(tank, fluid) * fluid.particle_spacing;
  }

  Eigen::AlignedBox3d automatic_fluid_domain(const sph::RectangularTank &tank,
                                             const Eigen::Vector3d &excursion, const double margin)
  {
    const Eigen::Vector3d lo(-0.5 * tank.length - excursion.x() - margin,
                             -0.5 * tank.breadth - excursion.y() - margin, -excursion.z() - margin);
    const Eigen::Vector3d hi(0.5 * tank.length + excursion.x() + margin,
                             0.5 * tank.breadth + excursion.y() + margin,
                             tank.height + excursion.z() + margin);
    return Eigen::AlignedBox3d(lo, hi);
  }

  std::vector<sph::RigidBodyState> tank_poses(const std::vector<mbd::PoseOffset> &offsets)
  {
    std::vector<sph::RigidBodyState> poses;
    for (const mbd::PoseOffset &o : offsets)
      {
        sph::RigidBodyState s;
        s.position = o.translation;
        s.rotation = rotation_from_roll_pitch_yaw(o.rotation);
        poses.push_back(s);
      }
    return poses;
  }

  TankMotionReach tank_motion_reach(const std::vector<mbd::PoseOffset> &offsets,
                                    const double sample_step, const sph::RectangularTank &tank)
  {
    const double    radius = std::hypot(0.5 * tank.length, 0.5 * tank.breadth, tank.height);
    TankMotionReach r;
    double          sweep = 0;
    for (std::size_t k = 0; k < offsets.size(); ++k)
      {
        r.excursion = r.excursion.cwiseMax(offsets[k].translation.cwiseAbs());
        sweep       = std::max(sweep, offsets[k].rotation.norm() * radius);
        if (k > 0)
          r.max_speed = std::max(r.max_speed,
                                 ((offsets[k].translation - offsets[k - 1].translation).norm() +
                                  (offsets[k].rotation - offsets[k - 1].rotation).norm() * radius) /
                                   sample_step);
      }
    r.excursion.array() += sweep;
    return r;
  }

  template <int dim>
  double water_acoustic_frequency(const sph::RectangularTank &tank, const double depth,
                                  const double speed_of_sound)
  {
    double wavelength = std::min(2. * tank.length, 4. * depth);
    if (dim == 3)
      wavelength = std::min(wavelength, 2. * tank.breadth);
    return speed_of_sound / wavelength;
  }

  template <int dim>
  void validate_fluid_run(const FluidRunSettings &settings,
                          const std::vector<sph::RigidBodyState> &poses)
  {
    const FluidRunSettings &c = settings;
    c.rig.schedule.validate();
    c.fluid.validate();
    try
      {
        c.tank.validate(c.fluid.particle_spacing, dim);
      }
    catch (const std::invalid_argument &e)
      {
        throw std::invalid_argument(std::string("Fluid/Particle spacing: ") + e.what());
      }
    const double h = c.fluid.smoothing_length<dim>();
    c.tank.require_inside(c.probes.p1(c.tank, h), "probe P1 (Probes/P1 height, Probes/Inset)", dim);
    c.tank.require_inside(c.probes.p2(c.tank, h),
                          "probe P2 (Probes/P2 distance from wall, Probes/Inset)", dim);
    for (const sph::TankPoint &p : c.probes.pressure_probes)
      c.tank.require_inside(p.point, "probe " + p.name + " (Probes/Pressure probes)", dim);
    for (const sph::TankPoint &g : c.probes.wave_gauges)
      c.tank.require_inside(Eigen::Vector3d(g.point.x(), g.point.y(), 0.5 * c.tank.height),
                            "wave gauge " + g.name + " (Probes/Wave gauges)", dim);
    c.coupling.validate();
    if (!(c.coupling.multibody_time_step <= 0.01 * c.rig.schedule.period))
      throw std::invalid_argument("Coupling/Multibody time step: expected a step of at most T/100");
    // The window holds the wrench constant and moves the walls on a secant: with 7 windows per
    // period of the water's transverse acoustic mode, the tank's rocking on its cells against
    // that mode grew at rest even with the coupling converged to 1e-10; with 14 and 28 it
    // decayed (benchmarks/coupling/README.md, 3-D tank).
    const double f_acoustic = water_acoustic_frequency<dim>(c.tank, c.depth(), c.fluid.speed_of_sound);
    if (c.coupling.exchange_interval > 0.1 / f_acoustic)
      throw std::invalid_argument(
        "Coupling/Exchange interval: " + std::to_string(c.coupling.exchange_interval) +
        " s is more than a tenth of the period of the water's highest fundamental acoustic mode (" +
        std::to_string(f_acoustic) + " Hz = c0 / min(2L, 2B, 4d) at c0 = " +
        std::to_string(c.fluid.speed_of_sound) + " m/s); expected at most " +
        std::to_string(0.1 / f_acoustic) +
        " s (with Coupling/Multibody time step no longer), or the tank's rocking on its cells "
        "against that mode can grow");
    sph::require_tank_inside_domain(c.domain, c.tank, wall_thickness<dim>(c.tank, c.fluid),
                                         dim, poses, "Coupling/Fluid domain");
  }

  template <int dim>
  FluidRunResult run_fluid(const FluidRunSettings &settings, FluidObserver<dim> *observer)
  {
    const auto              start = std::chrono::steady_clock::now();
    const FluidRunSettings &c     = settings;
    c.rig.schedule.validate();

    mbd::MultibodySystem system;
    RigParameters        p = c.rig.rig;
    p.with_cargo           = false;
    PlatformRig             rig(system, p, c.rig.motion);
    mbd::IntegratorSettings integration = c.rig.integrator;
    integration.time_step               = c.coupling.multibody_time_step;
    mbd::GeneralizedAlphaIntegrator integrator(system, integration);

    // The tank frame (origin at the centre of the inner bottom face) is where the fluid load
    // acts; the fluid's walls follow it.
    const mbd::Marker           frame = rig.tank().marker_at_world(Eigen::Vector3d::Zero());
    const coupling::CoupledBody body(frame, rig.tank_load());
    // A motion that starts away from home (a phase without the ramp, a table's first row)
    // takes the rig there first, so that the water settles where the tank starts.
    const mbd::PoseOffset start_offset = c.rig.motion->offset(0.);
    if (!start_offset.translation.isZero(0.) || !start_offset.rotation.isZero(0.))
      mbd::solve_static_equilibrium(system, 0.);

    sph::WeaklyCompressibleSPH<dim> fluid(c.fluid);
    const unsigned wall = sph::add_tank_fluid<dim>(fluid, c.tank, c.depth(), body.state(), c.domain);
    coupling::CoSimulationDriver<dim> driver(fluid, wall, system, integrator, body, c.coupling);

    const double                  h = fluid.smoothing_length();
    const sph::PressureProbe<dim> probe1(sph::from_3d<dim>(c.probes.p1(c.tank, h)), int(wall)),
      probe2(sph::from_3d<dim>(c.probes.p2(c.tank, h)), int(wall));
    std::vector<sph::PressureProbe<dim>>  probes;
    std::vector<sph::ElevationProbe<dim>> gauges;
    for (const sph::TankPoint &p : c.probes.pressure_probes)
      probes.emplace_back(sph::from_3d<dim>(p.point), int(wall));
    for (const sph::TankPoint &g : c.probes.wave_gauges)
      gauges.emplace_back(sph::from_3d<dim>(Eigen::Vector3d(g.point.x(), g.point.y(), 0.)),
                          c.tank.height, int(wall));
    std::vector<double> probe_peaks(probes.size(), 0.);

    CellMonitor  monitor(rig, c.rig.stress_model, c.rig.schedule.steady_start());
    const auto   take_sample = [&](const double t) {
      RigSample s = monitor.sample(t);
      sample_platform(rig, system, integrator, s);
      s.p1 = probe1.measure(fluid);
      s.p2 = probe2.measure(fluid);
      for (const auto &p : probes)
        s.pressures.push_back(p.measure(fluid));
      for (const auto &g : gauges)
        s.elevations.push_back(g.measure(fluid));
      return s;
    };
    const auto commit = [&](const RigSample &s) {
      monitor.commit(s);
      for (std::size_t k = 0; k < probes.size(); ++k)
        probe_peaks[k] = std::max(probe_peaks[k], s.pressures[k]);
      if (observer)
        observer->sample(s);
    };

    // The settling of a fine 3-D tank takes minutes: it gets its own progress line.
    io::ProgressDisplay settling(c.rig.label + ", settling", -c.coupling.settling_time, 0.);
    const sph::Wrench   hydrostatic = driver.start(
      [&]() { settling.update(fluid.time(), fluid.n_steps(), fluid.last_time_step()); });
    settling.finish(fluid.time(), fluid.n_steps());
    const unsigned long settling_steps = fluid.n_steps();
    if (observer)
      observer->settled(hydrostatic);
    commit(take_sample(0.));
    if (observer)
      observer->state(0., system);

    // The iterated scheme may repeat a window: its samples count only once it is accepted.
    std::vector<RigSample>     window_samples;
    coupling::CouplingObserver coupling_observer;
    coupling_observer.begin_pass     = [&]() { window_samples.clear(); };
    coupling_observer.multibody_step = [&](const double t) { window_samples.push_back(take_sample(t)); };
    coupling_observer.window_accepted = [&](const coupling::WindowReport &w) {
      for (const RigSample &s : window_samples)
        commit(s);
      if (observer)
        {
          observer->window(w, fluid);
          observer->state(w.end, system);
        }
    };

    const double        t_end = c.rig.schedule.end_time();
    io::ProgressDisplay progress(c.rig.label, 0.0, t_end);
    try
      {
        while (driver.time() < t_end - 1e-9)
          {
            driver.advance_window(coupling_observer);
            progress.update(driver.time(), fluid.n_steps(), fluid.last_time_step());
          }
      }
    catch (const sph::SimulationStopped &stop)
      {
        progress.finish(driver.time(), fluid.n_steps() - settling_steps);
        if (observer)
          observer->finish();
        throw std::runtime_error("coupled run stopped at t = " + std::to_string(stop.time) +
                                 " s: " + stop.reason + " (outputs up to then are valid)");
      }
    progress.finish(driver.time(), fluid.n_steps() - settling_steps);
    if (observer)
      observer->finish();

    const double   breadth = dim == 2 ? c.fluid.breadth : 1.;
    FluidRunResult r;
    static_cast<RunResult &>(r) = monitor.result(c.rig.schedule.steady_duration());
    const double g  = physical_constants::gravity;
    r.hydrostatic   = hydrostatic;
    r.fluid_mass    = fluid.total_fluid_mass() * breadth;
    r.excluded      = fluid.excluded_particles();
    r.excluded.mass *= breadth;
    r.static_axial  = -0.25 * (rig.supported_mass() - hydrostatic.force.z() / g) * g;
    r.max_residual  = driver.max_residual();
    r.windows       = driver.n_windows();
    r.iterations    = driver.total_iterations();
    r.unconverged   = driver.n_unconverged_windows();
    r.n_particles   = fluid.n_particles();
    r.sph_steps     = fluid.n_steps();
    r.max_fluid_speed = fluid.max_fluid_speed();
    r.probe_peaks     = probe_peaks;
    r.multibody_steps = static_cast<unsigned long>(std::llround(driver.time() / c.coupling.multibody_time_step));
    r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

  template double wall_thickness<2>(const sph::RectangularTank &, const sph::FluidParameters &);
  template double wall_thickness<3>(const sph::RectangularTank &, const sph::FluidParameters &);
  template double water_acoustic_frequency<2>(const sph::RectangularTank &, double, double);
  template double water_acoustic_frequency<3>(const sph::RectangularTank &, double, double);
  template void validate_fluid_run<2>(const FluidRunSettings &, const std::vector<sph::RigidBodyState> &);
  template void validate_fluid_run<3>(const FluidRunSettings &, const std::vector<sph::RigidBodyState> &);
  template FluidRunResult run_fluid<2>(const FluidRunSettings &, FluidObserver<2> *);
  template FluidRunResult run_fluid<3>(const FluidRunSettings &, FluidObserver<3> *);
} // namespace seiche::rig

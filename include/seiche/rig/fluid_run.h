// The paper's main case as a library run: the rig carries the tank of water; the SPH fluid
// and the multibody system are co-simulated window by window (coupling::CoSimulationDriver,
// the paper's Fig. 8 and eq. 15) from the settled, equilibrated state. Also the automatic
// fluid domain and the checks that the tank stays inside it.
#pragma once

#include <seiche/coupling/co_simulation_driver.h>
#include <seiche/coupling/coupling_settings.h>
#include <seiche/rig/rig_run.h>
#include <seiche/sph/fluid_parameters.h>
#include <seiche/sph/probes.h>
#include <seiche/sph/tank_particles.h>
#include <seiche/sph/weakly_compressible_sph.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace seiche::rig
{
  /// The pressure probes of the reference study: P1 on the +x wall at `p1_height`, P2 on the
  /// roof `p2_offset` from the +x wall, each `inset` smoothing lengths inside the fluid (the
  /// DBC gap; doc/validation.md §2); and the user's pressure probes (placed as given) and wave
  /// gauges (the free surface on the vertical line through the point). Tank frame.
  struct ProbeLayout
  {
    double p1_height = 0.5, p2_offset = 0.05, inset = 1.5;
    std::vector<sph::TankPoint> pressure_probes, wave_gauges;
    Eigen::Vector3d p1(const sph::RectangularTank &tank, double h) const
    {
      return {0.5 * tank.length - inset * h, 0., p1_height};
    }
    Eigen::Vector3d p2(const sph::RectangularTank &tank, double h) const
    {
      return {0.5 * tank.length - p2_offset, 0., tank.height - inset * h};
    }
  };

  struct FluidRunSettings
  {
    /// The rig without cargo; `rig.integrator.time_step` is set from the coupling's Δt_mbd.
    RigRunSettings             rig;
    coupling::CouplingSettings coupling;
    sph::RectangularTank       tank;
    double                     fill_ratio = 0.75;
    /// DBC by default, the platform scenes' walls (benchmarks/coupling/README.md).
    sph::FluidParameters       fluid = sph::FluidParameters::dbc_set();
    ProbeLayout                probes;
    Eigen::AlignedBox3d        domain; ///< world box the particles stay in

    double depth() const { return fill_ratio * tank.height; }
    /// The same rig with the solid filler of the water's density and depth (the paper's
    /// solid case) at the same multibody step and motion.
    RigRunSettings solid_filler() const;
  };

  /// Thickness of the tank's DBC wall: the given layers, else enough for the kernel support.
  template <int dim>
  double wall_thickness(const sph::RectangularTank &tank, const sph::FluidParameters &fluid);

  /// The fluid domain when the user gives none: the tank's box swept by the sway excursion
  /// (`excursion`, m, per axis), grown by `margin` on every side.
  Eigen::AlignedBox3d automatic_fluid_domain(const sph::RectangularTank &tank,
                                             const Eigen::Vector3d &excursion, double margin);

  /// The tank frame at each sampled platform offset (the tank sits at the home frame's origin).
  std::vector<sph::RigidBodyState> tank_poses(const std::vector<mbd::PoseOffset> &offsets);

  /// How far and how fast a prescribed motion moves the tank, from its offsets sampled every
  /// `sample_step` (check_motion_reachable): per world axis the largest translation plus the
  /// rotation's sweep of the tank's half-diagonal R (|angle| R, angles as roll, pitch, yaw
  /// norms), and the largest speed of a point of the tank, |Δtranslation|/Δt + |Δangles|/Δt R.
  struct TankMotionReach
  {
    Eigen::Vector3d excursion = Eigen::Vector3d::Zero();
    double          max_speed = 0;
  };
  TankMotionReach tank_motion_reach(const std::vector<mbd::PoseOffset> &offsets, double sample_step,
                                    const sph::RectangularTank &tank);

  /// The highest fundamental acoustic frequency of the weakly compressible water, c0 over the
  /// shortest of 2L, 2B (3-D only) and 4d (open surface): the standing sound waves along the
  /// tank, across it and in the depth. A low c0 puts the transverse one of a narrow 3-D tank
  /// among the rig's rocking modes (c0 = 19.8 m/s, B = 70 mm: 141 Hz).
  template <int dim>
  double water_acoustic_frequency(const sph::RectangularTank &tank, double depth,
                                  double speed_of_sound);

  /// Checks before any work that a fluid run with these settings is valid: tank and Δx,
  /// probes inside the fluid, coupling settings, Δt_mbd ≤ T/100, the exchange window at most a
  /// tenth of the period of water_acoustic_frequency, the tank inside the domain at every pose.
  /// Throws std::invalid_argument saying what is wrong.
  template <int dim>
  void validate_fluid_run(const FluidRunSettings &settings,
                          const std::vector<sph::RigidBodyState> &poses);

  /// What a coupled run produces beyond the rig's samples.
  template <int dim>
  class FluidObserver : public RigObserver
  {
  public:
    /// The fluid after the settling, before the first window (probes at t = 0 are in the
    /// first sample).
    virtual void settled(const sph::Wrench & /*hydrostatic*/) {}
    /// A window was accepted; the fluid is at its end.
    virtual void window(const coupling::WindowReport &, const sph::WeaklyCompressibleSPH<dim> &)
    {}
  };

  struct FluidRunResult : RunResult
  {
    sph::Wrench            hydrostatic;
    double                 fluid_mass = 0; ///< whole tank (× breadth in 2-D), kg
    sph::ExcludedParticles excluded;       ///< whole-tank mass
    double                 max_residual = 0;
    unsigned               windows = 0, iterations = 0, unconverged = 0;
    std::size_t            n_particles = 0;
    unsigned long          sph_steps = 0;
    double                 max_fluid_speed = 0; ///< largest fluid particle |v| of the run, m/s
    std::vector<double>    probe_peaks; ///< of ProbeLayout::pressure_probes, in order (Pa)
  };

  /// The coupled run. A fluid that stops (sph::SimulationStopped) ends the run with
  /// std::runtime_error naming the time and the reason, after `observer->finish()`.
  template <int dim>
  FluidRunResult run_fluid(const FluidRunSettings &settings, FluidObserver<dim> *observer = nullptr);
} // namespace seiche::rig

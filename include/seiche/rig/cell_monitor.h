// What the load cells see during a platform run, and the one rule by which their peaks are
// taken; used alike by the solid-filler run and the coupled fluid run.
//
// Peak rule. The stress peak that the verdict judges (`peak_von_mises`) is taken after the
// amplitude ramp, from t₀ + ramp to the end: the C² envelope's derivatives raise the platform's
// acceleration above A ω² for a moment, a start-up device the reference study's run lacks
// (doc/reference_study.md). The peak over the whole run is kept beside it
// (`peak_von_mises_with_ramp`). The envelopes of forces, bolt loads and pressures, which the
// cells' ratings and the bolt check use, cover the whole run, ramp included (conservative).
#pragma once

#include <seiche/assessment/bolt_check.h>
#include <seiche/rig/platform_rig.h>

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace seiche::rig
{
  /// Hot-spot stress of a rigid cell from its forces: the linear influence of the axial and
  /// side forces (Pa/N, from the load-cell static scene), σ = |F_a| k_a + |F_side| k_s (the
  /// two peaks superposed, conservative). Unused for flexible cells, whose stress comes from
  /// the superelement's stress modes.
  struct InfluenceStressModel
  {
    double per_axial_force = 0; ///< Pa/N
    double per_side_force  = 0; ///< Pa/N
    bool   defined() const { return per_axial_force > 0; }
  };

  /// The state of the rig after one multibody step.
  struct RigSample
  {
    double                     t = 0;
    std::array<double, 4>      axial{};     ///< cell axial force, tension positive (N)
    std::array<double, 4>      von_mises{}; ///< hot-spot von Mises (Pa); 0 without a model
    std::array<mbd::Wrench, 4> wrench{};    ///< cell on jig, world axes, about the top node
    double                     tank_acceleration_x = 0;
    double                     p1 = 0, p2 = 0; ///< fluid probes (Pa); 0 in the solid run
    /// The user's pressure probes (Pa) and wave gauges (m, tank frame), in the order of
    /// rig::ProbeLayout's lists; empty in the solid run.
    std::vector<double> pressures, elevations;
    /// Top plate: position (m), roll, pitch, yaw (rad); legs: lengths (m) and forces (N).
    Eigen::Vector3d       plate_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d       plate_roll_pitch_yaw = Eigen::Vector3d::Zero();
    std::array<double, 6> leg_lengths{}, actuator_forces{};
    double                energy = 0, constraint_violation = 0;
    unsigned              newton_iterations = 0;
    /// Flexible cells: Craig–Bampton coordinates and body frame (empty for rigid cells), so
    /// that a peak found when a coupled window is accepted is recorded at its own instant.
    std::array<Eigen::VectorXd, 4> cell_coordinates;
    std::array<Eigen::Vector3d, 4> cell_position{};
    std::array<Eigen::Matrix3d, 4> cell_rotation{};
  };

  /// The figures of one run that the assessment needs.
  struct RunResult
  {
    double   peak_von_mises = 0, peak_time = 0, peak_von_mises_with_ramp = 0;
    unsigned peak_cell = 0;
    double   peak_axial = 0, peak_axial_time = 0, peak_side = 0, peak_mean_f13 = 0;
    unsigned peak_axial_cell = 0;
    double   peak_p1 = 0, peak_p2 = 0;
    double   static_axial = 0;          ///< per cell at rest, tension positive (N)
    double   supported_mass = 0;        ///< jig, tank and cargo (kg)
    double   max_constraint_violation = 0;
    double   simulated_time = 0;
    unsigned long multibody_steps = 0;
    bool     has_stress = false;        ///< false: rigid cells without an influence model
    /// Envelope of each cell's tension, side force and bending moment over the run.
    std::array<assessment::BoltLoad, 4> bolt_envelope{};
    std::array<std::vector<double>, 4> signed_stress; ///< after the ramp, sign of the axial force
    std::vector<double>                steady_times;  ///< the times of signed_stress's samples
    /// Hot-spot von Mises of each cell in the first sample, the state at rest (dead load).
    std::array<double, 4>              static_von_mises{};
    double                             steady_duration = 0;
    /// The most-stressed flexible cell at its peak: Craig–Bampton coordinates and frame.
    Eigen::VectorXd peak_q;
    Eigen::Vector3d peak_position = Eigen::Vector3d::Zero();
    Eigen::Matrix3d peak_rotation = Eigen::Matrix3d::Identity();
    double          wall_time = 0;
  };

  class CellMonitor
  {
  public:
    /// `steady_start`: the end of the ramp, where the judged stress peak starts to count.
    CellMonitor(const PlatformRig &rig, const InfluenceStressModel &stress_model,
                double steady_start);

    /// The hot-spot von Mises stress of cell i in the present state.
    double von_mises(unsigned i) const;

    /// The cells now, without the platform's leg forces (they need the integrator).
    RigSample sample(double t) const;

    /// Take a sample into the peaks and envelopes; samples come in time order.
    void commit(const RigSample &s);

    /// The figures so far; `steady_duration` is the length of the part after the ramp.
    RunResult result(double steady_duration) const;

    bool has_stress() const { return stress_available; }

  private:
    const PlatformRig   &rig;
    InfluenceStressModel model;
    double               steady_start;
    bool                 stress_available;
    bool                 started = false;
    RunResult            r;
  };
} // namespace seiche::rig

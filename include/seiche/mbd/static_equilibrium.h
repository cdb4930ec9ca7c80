// Static equilibrium under gravity and the force elements, with the constraints enforced:
// Newton on [K Φ_qᵀ; Φ_q 0][Δq; Δλ] = −[Φ_qᵀλ − Q; Φ] with the velocities zero. Every dynamic
// run starts from it, so that the bushings do not drop the rig at t = 0.
#pragma once

#include <seiche/mbd/multibody_system.h>

namespace seiche::mbd
{
  struct StaticSettings
  {
    unsigned max_iterations = 50;
    double   tolerance      = 1e-12; ///< on the configuration correction (m, rad, modal)
  };

  struct StaticReport
  {
    unsigned        iterations = 0;
    double          correction = 0;
    Eigen::VectorXd lagrange_multipliers;
  };

  /// Move the system to its equilibrium at `time` (drivers at their values then); throws
  /// std::runtime_error when Newton does not converge or the system is a mechanism.
  StaticReport solve_static_equilibrium(MultibodySystem &system, double time,
                                        const StaticSettings &settings = {});
} // namespace seiche::mbd

// Fatigue damage of a stress history at a hot spot: rainflow cycles (ASTM E1049) against an
// S–N curve, summed by the Palmgren–Miner rule D = Σ n_i / N_i. The curve is a Basquin line
// through two points, S_a = S_1 (N / N_1)^(−1/m), with an endurance limit below which a cycle
// does no damage; amplitudes with a tensile mean are first corrected to an equivalent fully
// reversed amplitude by Goodman's line S_ar = S_a / (1 − S_m / S_u). Plain C++, no Eigen.
#pragma once

#include <seiche/assessment/rainflow_counter.h>

#include <string>
#include <vector>

namespace seiche::assessment
{
  struct SnCurve
  {
    double cycles_1 = 1e3, amplitude_1 = 0;  ///< a point of the finite-life line (cycles, Pa)
    double cycles_2 = 1e6, amplitude_2 = 0;  ///< a second point, at the knee
    double endurance_limit = 0;              ///< amplitude (Pa) below which N is infinite
    double ultimate_strength = 0;            ///< S_u for the Goodman correction (Pa)
    std::string source;

    /// Throws std::invalid_argument naming the entry.
    void validate() const;
    /// Basquin exponent m of N ∝ S_a^(−m).
    double slope() const;
    /// Cycles to failure at a fully reversed amplitude (infinity at or below the endurance limit).
    double cycles_to_failure(double amplitude) const;
    /// Goodman's equivalent fully reversed amplitude (compressive means not credited).
    double equivalent_amplitude(double amplitude, double mean) const;
  };

  struct FatigueResult
  {
    double damage           = 0; ///< Miner's sum over the history
    double largest_amplitude = 0; ///< largest equivalent amplitude (Pa)
    double endurance_ratio  = 0; ///< largest equivalent amplitude / endurance limit
    double n_cycles         = 0;
  };

  FatigueResult fatigue_damage(const std::vector<RainflowCycle> &cycles, const SnCurve &curve);
} // namespace seiche::assessment

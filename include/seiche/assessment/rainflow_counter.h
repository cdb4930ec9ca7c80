// Rainflow cycle counting of a load or stress history, ASTM E1049-85 (reapproved 2017) §5.4.4:
// the history is reduced to its reversals (peaks and valleys) and ranges are extracted with the
// three-point rule; ranges that contain the starting point count as half cycles, and what is
// left at the end counts as half cycles. Plain C++, no Eigen.
#pragma once

#include <vector>

namespace seiche::assessment
{
  struct RainflowCycle
  {
    double range = 0; ///< peak-to-valley (stress units of the input)
    double mean  = 0;
    double count = 0; ///< 0.5 or 1
    double amplitude() const { return 0.5 * range; }
  };

  /// The peaks and valleys of `series` (plateaus collapsed, first and last points kept).
  std::vector<double> reversals(const std::vector<double> &series);

  /// All cycles and half cycles of `series`.
  std::vector<RainflowCycle> rainflow_count(const std::vector<double> &series);
} // namespace seiche::assessment

// The uncertainty band of a coupled run's judged stress (the statistic the verdict judges:
// the peak von Mises, or the Gumbel design stress of the per-period peaks), from companion
// runs: the relative change of that statistic against a companion at a coarser Δx, plus its
// change between
// two Δt_mbd (the exchange interval scaled alike), plus the largest change over companions on
// cell grids shifted by fractions of Δx (the same physics, only the order of the floating-
// point sums changed: the round-off scatter that the chaotic wall impacts amplify). The parts
// are added, a conservative band for this run, the finer of each pair. The cells' peak axial
// and side forces get bands of their own from the same companions, formed alike, for the
// load-cell ratings. Companions write no files.
#pragma once

#include <seiche/rig/fluid_run.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace seiche::rig
{
  struct BandSettings
  {
    double       spacing_ratio   = 0; ///< companion Δx = ratio × Δx (0: none)
    double       time_step_ratio = 0; ///< companion Δt_mbd = ratio × Δt_mbd (0: none)
    /// The Δt_mbd companion runs at the companion Δx (and is compared with it).
    bool         time_step_at_companion = false;
    unsigned int round_off_runs = 0; ///< companions on shifted cell grids

    bool any() const { return spacing_ratio > 0 || time_step_ratio > 0 || round_off_runs > 0; }
    /// Throws std::invalid_argument naming the entry of subsection Assessment.
    void validate() const;
  };

  /// One run that entered the band.
  struct BandRun
  {
    std::string what;
    double      spacing = 0, time_step = 0, peak_von_mises = 0, peak_mean_f13 = 0, wall_time = 0;
    double      peak_axial = 0, peak_side = 0; ///< the cells' peak axial and side forces (N)
    double      judged_stress = 0; ///< the band's statistic of this run (Pa)
  };

  /// The statistic the band compares between runs, named for the report.
  struct BandStatistic
  {
    std::string                              name;
    std::function<double(const RunResult &)> of;
  };

  struct UncertaintyBand
  {
    /// Relative changes (fractions); −1 where not computed.
    double band = -1, spacing = -1, time_step = -1, round_off = -1;
    /// The bands of the cells' peak axial and side forces (the same three parts, added; −1
    /// where not computed).
    double axial_force = -1, side_force = -1;
    double companions_wall_time = 0;
    std::string          description; ///< what was compared, for the report
    std::vector<BandRun> runs;        ///< this run first, then the companions
    bool computed() const { return band >= 0; }
  };

  /// The companion with Δx and/or Δt_mbd (and the window) scaled.
  FluidRunSettings band_companion(const FluidRunSettings &run, const BandSettings &band,
                                  bool spacing, bool time_step);

  /// The k-th round-off companion (k = 1 … n): the domain's lower corner moved by
  /// k Δx/(n + 2), never a whole cell, so that each companion sorts its particles anew.
  FluidRunSettings round_off_companion(const FluidRunSettings &run, const BandSettings &band,
                                       unsigned int k);

  /// The automatic fluid domain of a run and its companions: the tank swept by `excursion`,
  /// grown by a tenth of the tank's length plus the thicker wall of the run and its Δx
  /// companion, so that all runs share one domain (a domain that grew with the companion's
  /// wall would shift its cell grid, which alone moves the chaotic impact peak).
  template <int dim>
  Eigen::AlignedBox3d shared_fluid_domain(const FluidRunSettings &run, const BandSettings &band,
                                          const Eigen::Vector3d &excursion);

  /// Checks before any work that every companion is a valid run.
  template <int dim>
  void validate_band_companions(const FluidRunSettings &run, const BandSettings &band,
                                const std::vector<sph::RigidBodyState> &poses);

  /// Runs the companions and forms the band of `statistic` around `this_run`.
  template <int dim>
  UncertaintyBand compute_uncertainty_band(const FluidRunSettings &run, const BandSettings &band,
                                           const RunResult &this_run, const BandStatistic &statistic);
} // namespace seiche::rig

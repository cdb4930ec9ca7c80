// The thread count of each SPH step, chosen by measuring (doc/field_notes.md, "OpenMP"). On a
// machine shared with other work a step on all cores waits at every barrier for the thread
// that the other work delays, and can be slower than a step on fewer threads; on an idle
// machine all cores are faster. The tuner runs the steps on its current count, every so often
// tries a neighbouring count for a few steps, and keeps whichever was faster. A step's results
// do not depend on its thread count (WeaklyCompressibleSPH::step), so the choice changes only
// the speed.
#pragma once

#include <array>

namespace seiche::sph
{
  class ThreadCountTuner
  {
  public:
    /// The thread count for the next step, from 1 to max_threads.
    unsigned int next(unsigned int max_threads);

    /// The wall time of the step run on the count next() returned last.
    void record(double seconds);

    /// Steps on the current count between trials: it starts at first_interval, doubles (up to
    /// max_interval) after each trial that keeps the count, and falls back after a change.
    static constexpr unsigned int first_interval = 16, max_interval = 1024;
    /// Steps of a trial, and the factor by which its mean time must beat the recent mean.
    static constexpr unsigned int trial_steps = 4;
    static constexpr double       required_gain = 0.93;

  private:
    unsigned int current = 0, trial = 0, trial_left = 0, interval = first_interval;
    unsigned int until_trial = first_interval;
    bool         downwards   = true;
    double       trial_time  = 0;
    /// The latest step times on the current count (a ring).
    std::array<double, 8> recent{};
    unsigned int          n_recent = 0;
  };
} // namespace seiche::sph

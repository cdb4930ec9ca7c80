#include <seiche/sph/thread_count_tuner.h>

#include <algorithm>

namespace seiche::sph
{
  unsigned int ThreadCountTuner::next(const unsigned int max_threads)
  {
    if (current == 0 || current > max_threads)
      {
        // A new limit (OpenMP's thread count changed): start again from all threads.
        current     = max_threads;
        trial_left  = 0;
        n_recent    = 0;
        interval    = first_interval;
        until_trial = first_interval;
      }
    if (trial_left > 0)
      return trial;
    if (until_trial == 0 && n_recent >= recent.size() / 2)
      {
        // A neighbouring count, downwards and upwards in turn.
        const bool down = (downwards && current > 1) || current == max_threads;
        downwards       = !downwards;
        if (down ? current > 1 : current < max_threads)
          {
            trial      = down ? current - 1 : current + 1;
            trial_left = trial_steps;
            trial_time = 0;
            return trial;
          }
      }
    return current;
  }

  void ThreadCountTuner::record(const double seconds)
  {
    if (trial_left > 0)
      {
        trial_time += seconds;
        if (--trial_left > 0)
          return;
        const unsigned int n = std::min<unsigned int>(n_recent, recent.size());
        double             recent_time = 0;
        for (unsigned int k = 0; k < n; ++k)
          recent_time += recent[k];
        if (trial_time / trial_steps < required_gain * recent_time / n)
          {
            current  = trial;
            n_recent = 0;
            interval = first_interval;
          }
        else
          interval = std::min(2 * interval, max_interval);
        until_trial = interval;
        return;
      }
    recent[n_recent % recent.size()] = seconds;
    ++n_recent;
    if (until_trial > 0)
      --until_trial;
  }
} // namespace seiche::sph

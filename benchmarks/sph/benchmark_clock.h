// Shared by the SPH benchmarks: the wall-clock time since a start, and the machine's 1-minute
// load average (written beside every timing: on a shared machine a timing means little
// without it).
#pragma once

#include <chrono>
#include <fstream>

namespace seiche::sph::benchmark_support
{
  inline double seconds_since(const std::chrono::steady_clock::time_point &start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// The 1-minute load average from /proc/loadavg; −1 where it cannot be read.
  inline double load_average()
  {
    std::ifstream in("/proc/loadavg");
    double        load = -1;
    in >> load;
    return load;
  }
} // namespace seiche::sph::benchmark_support

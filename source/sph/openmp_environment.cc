#include <seiche/sph/openmp_environment.h>

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace seiche::sph
{
  namespace
  {
    /// Set in the environment of the fresh start, so that it does not start itself again.
    constexpr const char *restarted_marker = "SEICHE_OPENMP_ENVIRONMENT";

    /// Spins of a thread waiting at a barrier before it sleeps. libgomp's default (300 000
    /// `pause` spins, milliseconds) keeps a waiting thread busy while its partner is
    /// descheduled by another process's work; with a count of 0 (OMP_WAIT_POLICY=passive)
    /// every barrier pays a wake-up from sleep. A few microseconds of spinning covers the
    /// usual imbalance at a barrier of an idle machine (benchmarks/sph/README.md).
    constexpr const char *spin_count = "10000";

    bool is_set(const char *name)
    {
      const char *v = std::getenv(name);
      return v != nullptr && v[0] != '\0';
    }

    /// The cgroup v2 quota in CPUs ("max" or absent: none), rounded up.
    unsigned int cgroup_cores()
    {
      std::ifstream in("/sys/fs/cgroup/cpu.max");
      std::string   quota;
      double        period = 0;
      if (!(in >> quota >> period) || quota == "max" || !(period > 0))
        return 0;
      const double cores = std::stod(quota) / period;
      return cores > 0 ? unsigned(std::ceil(cores)) : 0;
    }
  } // namespace

  unsigned int available_cores()
  {
    unsigned int cores = 0;
    cpu_set_t    set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0)
      cores = unsigned(CPU_COUNT(&set));
    if (cores == 0)
      {
        const long online = sysconf(_SC_NPROCESSORS_ONLN);
        cores             = online > 0 ? unsigned(online) : 1;
      }
    if (const unsigned int quota = cgroup_cores(); quota > 0 && quota < cores)
      cores = quota;
    return cores;
  }

  std::vector<std::pair<std::string, std::string>> missing_openmp_settings()
  {
    std::vector<std::pair<std::string, std::string>> settings;
    if (is_set(restarted_marker))
      return settings;
    if (!is_set("OMP_WAIT_POLICY") && !is_set("GOMP_SPINCOUNT"))
      settings.emplace_back("GOMP_SPINCOUNT", spin_count);
    if (!is_set("OMP_NUM_THREADS"))
      settings.emplace_back("OMP_NUM_THREADS", std::to_string(available_cores()));
    return settings;
  }

  void ensure_openmp_environment(char **argv)
  {
    const auto settings      = missing_openmp_settings();
    bool       needs_restart = false;
    for (const auto &[name, value] : settings)
      needs_restart = needs_restart || name != "OMP_NUM_THREADS";
    if (!needs_restart)
      {
        // The thread count alone can still be changed at run time.
        if (!settings.empty())
          omp_set_num_threads(int(available_cores()));
        return;
      }
    for (const auto &[name, value] : settings)
      setenv(name.c_str(), value.c_str(), 0);
    setenv(restarted_marker, "1", 1);
    execv("/proc/self/exe", argv);
    // Only reached if the new start failed: go on with libgomp's defaults.
    unsetenv(restarted_marker);
  }
} // namespace seiche::sph

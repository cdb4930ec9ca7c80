// The OpenMP settings of a program that runs the SPH solver. libgomp reads OMP_WAIT_POLICY,
// GOMP_SPINCOUNT and OMP_NUM_THREADS once, while it is loaded, before main() runs, so setting
// them later changes nothing; a program that wants other defaults than libgomp's starts itself
// again with them set (doc/field_notes.md, "OpenMP").
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace seiche::sph
{
  /// Cores this process may run on: the CPUs of its affinity mask, capped by the cgroup CPU
  /// quota (cgroup v2 `cpu.max`) where one is set. At least 1.
  unsigned int available_cores();

  /// The variables, with their values, that ensure_openmp_environment() would add to the
  /// current environment: GOMP_SPINCOUNT (a short spin, then sleep at a barrier) unless
  /// OMP_WAIT_POLICY or GOMP_SPINCOUNT is set, and OMP_NUM_THREADS = available_cores() unless
  /// it is set. Empty once the program has been started again by ensure_openmp_environment().
  std::vector<std::pair<std::string, std::string>> missing_openmp_settings();

  /// Call first in main(), with main's argv: where missing_openmp_settings() is not empty,
  /// sets those variables and replaces the process by a fresh start of the same executable
  /// (/proc/self/exe) with the same arguments, so that libgomp reads them. Returns where there
  /// is nothing to set, and where the new start fails (the run then goes on with libgomp's
  /// defaults). Variables the user set are never changed.
  void ensure_openmp_environment(char **argv);
} // namespace seiche::sph

// The executable picks its OpenMP settings where the user has not (sph/openmp_environment.h):
// a short spin at barriers and one thread per available core, in effect from its start (the
// OpenMP run time reports them, OMP_DISPLAY_ENV); what the user set is kept, without a restart.
#include <seiche/sph/openmp_environment.h>

#include "run_seiche.h"

#include <gtest/gtest.h>

#include <sched.h>

#include <regex>

using namespace seiche::testing;

namespace
{
  /// `seiche --help` with the OpenMP variables unset except `settings`, and the run time's
  /// report of the settings in effect.
  RunResult help_with(const std::string &settings)
  {
    const std::string env = "env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT -u OMP_NUM_THREADS "
                            "-u SEICHE_OPENMP_ENVIRONMENT OMP_DISPLAY_ENV=verbose " +
                            settings + " ";
    return run_seiche("--help", env);
  }

  /// The value of `name` in the last report (the one of the process that ran).
  std::string reported(const std::string &output, const std::string &name)
  {
    const std::regex line(name + " = '([^']*)'");
    std::string      value;
    for (auto it = std::sregex_iterator(output.begin(), output.end(), line);
         it != std::sregex_iterator(); ++it)
      value = (*it)[1];
    return value;
  }

  std::size_t reports(const std::string &output)
  {
    std::size_t count = 0;
    for (std::size_t p = output.find("OPENMP DISPLAY ENVIRONMENT BEGIN"); p != std::string::npos;
         p            = output.find("OPENMP DISPLAY ENVIRONMENT BEGIN", p + 1))
      ++count;
    return count;
  }
} // namespace

TEST(OpenMPEnvironment, ChosenWhereTheUserSetNothing)
{
  const auto r = help_with("");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(reports(r.output), 2u) << r.output; // libgomp's defaults, then the fresh start
  EXPECT_EQ(reported(r.output, "GOMP_SPINCOUNT"), "10000") << r.output;
  EXPECT_EQ(reported(r.output, "OMP_WAIT_POLICY"), "PASSIVE") << r.output;
  EXPECT_EQ(reported(r.output, "OMP_NUM_THREADS"),
            std::to_string(seiche::sph::available_cores()))
    << r.output;
  EXPECT_NE(r.output.find("Usage:"), std::string::npos);
}

TEST(OpenMPEnvironment, WhatTheUserSetIsKept)
{
  auto r = help_with("OMP_WAIT_POLICY=active OMP_NUM_THREADS=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(reports(r.output), 1u) << r.output; // no fresh start
  EXPECT_EQ(reported(r.output, "OMP_WAIT_POLICY"), "ACTIVE") << r.output;
  EXPECT_EQ(reported(r.output, "OMP_NUM_THREADS"), "1") << r.output;

  r = help_with("OMP_NUM_THREADS=1");
  EXPECT_EQ(reported(r.output, "OMP_NUM_THREADS"), "1") << r.output;
  EXPECT_EQ(reported(r.output, "GOMP_SPINCOUNT"), "10000") << r.output;

  r = help_with("GOMP_SPINCOUNT=123");
  EXPECT_EQ(reports(r.output), 1u) << r.output;
  EXPECT_EQ(reported(r.output, "GOMP_SPINCOUNT"), "123") << r.output;
}

TEST(OpenMPEnvironment, AvailableCoresWithinTheAffinityMask)
{
  const unsigned int cores = seiche::sph::available_cores();
  EXPECT_GE(cores, 1u);
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof(set), &set), 0);
  EXPECT_LE(cores, unsigned(CPU_COUNT(&set)));
}

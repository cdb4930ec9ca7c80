// The thread-count tuner keeps the faster count: it leaves all threads in place where they are
// faster or no slower, moves to fewer where fewer are faster (a busy machine), and back.
#include <seiche/sph/thread_count_tuner.h>

#include <gtest/gtest.h>

#include <functional>

using namespace seiche::sph;

namespace
{
  /// Steps run with step_time(thread count) as each step's time; the share of the steps run
  /// on each count (index 1 and 2).
  std::array<double, 3> run(ThreadCountTuner &tuner, const int steps,
                            const std::function<double(unsigned int)> &step_time)
  {
    std::array<double, 3> share{};
    for (int k = 0; k < steps; ++k)
      {
        const unsigned int team = tuner.next(2);
        EXPECT_GE(team, 1u);
        EXPECT_LE(team, 2u);
        share[team] += 1. / steps;
        tuner.record(step_time(team));
      }
    return share;
  }
} // namespace

TEST(ThreadCountTuner, KeepsAllThreadsWhereTheyAreFaster)
{
  ThreadCountTuner tuner;
  // Two threads 1.6 times as fast: the trials of one thread take under 2 % of the steps.
  const auto share = run(tuner, 4000, [](unsigned int team) { return team == 2 ? 1. : 1.6; });
  EXPECT_GT(share[2], 0.98);
  EXPECT_EQ(tuner.next(2), 2u);
}

TEST(ThreadCountTuner, KeepsAllThreadsWhenNoFaster)
{
  ThreadCountTuner tuner;
  const auto share = run(tuner, 4000, [](unsigned int) { return 1.; });
  EXPECT_GT(share[2], 0.98);
}

TEST(ThreadCountTuner, MovesToFewerThreadsWhenTheyAreFasterAndBack)
{
  ThreadCountTuner tuner;
  // A busy machine: two threads wait for each other at every barrier.
  auto share = run(tuner, 2000, [](unsigned int team) { return team == 2 ? 3. : 1.; });
  EXPECT_GT(share[1], 0.95);
  EXPECT_EQ(tuner.next(2), 1u);
  tuner.record(1.);
  // The machine is idle again: back to two threads within a few trial intervals.
  run(tuner, 2 * ThreadCountTuner::max_interval, [](unsigned int team) { return team == 2 ? 1. : 1.6; });
  share = run(tuner, 2000, [](unsigned int team) { return team == 2 ? 1. : 1.6; });
  EXPECT_GT(share[2], 0.95);
}

TEST(ThreadCountTuner, OneThreadAllowedMeansOneThread)
{
  ThreadCountTuner tuner;
  for (int k = 0; k < 200; ++k)
    {
      EXPECT_EQ(tuner.next(1), 1u);
      tuner.record(1.);
    }
}

// Rainflow counting against the worked example of ASTM E1049-85 (2017), Fig. 6 / §5.4.4:
// the history −2, 1, −3, 5, −1, 3, −4, 4, −2 gives ranges 3 (½), 4 (1½), 6 (½), 8 (1), 9 (½).
#include <seiche/assessment/rainflow_counter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace seiche::assessment;

TEST(Rainflow, AstmE1049WorkedExample)
{
  const auto cycles = rainflow_count({-2, 1, -3, 5, -1, 3, -4, 4, -2});
  std::map<double, double> counts;
  double                   total = 0;
  for (const auto &c : cycles)
    {
      counts[c.range] += c.count;
      total += c.count;
    }
  const std::map<double, double> expected = {{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(counts, expected);
  EXPECT_DOUBLE_EQ(total, 4.0);
}

TEST(Rainflow, ReversalsDropIntermediatePointsAndPlateaus)
{
  EXPECT_EQ(reversals({0, 1, 2, 2, 3, 1, 0, 0, -1, 4}), (std::vector<double>{0, 3, -1, 4}));
}

TEST(Rainflow, SineHistoryGivesOneCyclePerPeriod)
{
  // A sine of amplitude 2 about a mean of 5 over 10 periods, starting at phase 0.3 rad: about
  // 10 cycles of range 4 in all, as full cycles or pairs of half cycles (E1049 counts ranges
  // that hold the current starting point as halves); 40 samples a period put the reversals
  // within 2 (1 − cos(π/40)) = 0.006 of the true peaks. Only the first range is shorter.
  std::vector<double> s;
  for (int i = 0; i <= 10 * 40; ++i)
    s.push_back(5 + 2 * std::sin(2 * M_PI * i / 40.0 + 0.3));
  double at_range_4 = 0, total = 0;
  for (const auto &c : rainflow_count(s))
    {
      EXPECT_LE(c.range, 4.0 + 1e-12);
      if (std::abs(c.range - 4.0) < 0.013)
        {
          EXPECT_NEAR(c.mean, 5.0, 0.01);
          at_range_4 += c.count;
        }
      total += c.count;
    }
  EXPECT_GE(at_range_4, 9.5);
  EXPECT_LE(total, 10.5);
}

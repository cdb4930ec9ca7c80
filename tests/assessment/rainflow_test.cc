// Rainflow counting against the worked example of ASTM E1049-85 (2017), Fig. 6 / §5.4.4:
// the history −2, 1, −3, 5, −1, 3, −4, 4, −2 gives ranges 3 (½), 4 (1½), 6 (½), 8 (1), 9 (½).
#include <seiche/assessment/rainflow_counter.h>

#include <gtest/gtest.h>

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

TEST(Rainflow, SineHistoryGivesOneFullCyclePerPeriod)
{
  // A sine of amplitude 2 about a mean of 5, 10 periods: 10 cycles of range 4, mean 5
  // (hand count: every inner loop closes; the ends leave two half cycles).
  std::vector<double> s;
  for (int i = 0; i <= 10 * 40; ++i)
    s.push_back(5 + 2 * std::sin(2 * M_PI * i / 40.0 + 0.3));
  double n = 0;
  for (const auto &c : rainflow_count(s))
    {
      EXPECT_NEAR(c.range, 4.0, 0.05);
      EXPECT_NEAR(c.mean, 5.0, 0.05);
      n += c.count;
    }
  EXPECT_NEAR(n, 10.0, 0.51);
}

// S–N damage by hand: a Basquin line through (1e3, 400 MPa) and (1e6, 200 MPa) has
// m = log(1000)/log(2) = 9.9658; at 300 MPa N = 1e3 (400/300)^m = 1.7583e4 cycles.
#include <seiche/assessment/fatigue_damage.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace seiche::assessment;

namespace
{
  SnCurve curve()
  {
    SnCurve c;
    c.cycles_1 = 1e3;
    c.amplitude_1 = 400e6;
    c.cycles_2 = 1e6;
    c.amplitude_2 = 200e6;
    c.endurance_limit = 200e6;
    c.ultimate_strength = 505e6;
    return c;
  }
} // namespace

TEST(Fatigue, BasquinLineByHand)
{
  const SnCurve c = curve();
  EXPECT_NEAR(c.slope(), std::log(1000.) / std::log(2.), 1e-12);
  EXPECT_NEAR(c.cycles_to_failure(300e6), 1e3 * std::pow(4. / 3., std::log(1000.) / std::log(2.)),
              1e-6);
  EXPECT_NEAR(c.cycles_to_failure(300e6), 1.7583e4, 1.);
  EXPECT_TRUE(std::isinf(c.cycles_to_failure(150e6)));
}

TEST(Fatigue, MinerSumAndGoodman)
{
  const SnCurve c = curve();
  // 100 fully reversed cycles at 300 MPa (range 600) and 1000 below the endurance limit.
  std::vector<RainflowCycle> cycles = {{600e6, 0, 1.0}};
  cycles.resize(100, cycles.front());
  cycles.push_back({200e6, 0, 1000.});
  const FatigueResult r = fatigue_damage(cycles, c);
  EXPECT_NEAR(r.damage, 100 / 1.7583e4, 1e-6);
  EXPECT_NEAR(r.endurance_ratio, 1.5, 1e-12);
  // Goodman: amplitude 100 MPa at mean 252.5 MPa (S_u / 2) is equivalent to 200 MPa.
  EXPECT_NEAR(c.equivalent_amplitude(100e6, 252.5e6), 200e6, 1e-3);
  EXPECT_DOUBLE_EQ(c.equivalent_amplitude(100e6, -50e6), 100e6);
}

TEST(Fatigue, BadCurveNamesTheEntry)
{
  SnCurve c = curve();
  c.amplitude_2 = 500e6;
  EXPECT_THROW(
    {
      try
        {
          c.validate();
        }
      catch (const std::invalid_argument &e)
        {
          EXPECT_NE(std::string(e.what()).find("Fatigue/S-N points"), std::string::npos);
          throw;
        }
    },
    std::invalid_argument);
}

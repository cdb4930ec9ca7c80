// The dam break of tests/sph/dam_break_test.cc at a/Δx = 20, 40 and 80 (label validation:
// about 45 s on two idle cores): the signed lead stays between 0.1 and 0.4 and converges, its
// change from 40 to 80 smaller than from 20 to 40 (measured +0.240, +0.287, +0.316).
#include <gtest/gtest.h>

#include "dam_break_setup.h"

using namespace seiche::sph;

TEST(DamBreakFine, FrontLeadsMartinMoyce)
{
  const auto coarse = test_support::martin_moyce_errors(20);
  const auto medium = test_support::martin_moyce_errors(40);
  const auto fine   = test_support::martin_moyce_errors(80);
  EXPECT_GT(fine.mean_signed, 0.1);
  EXPECT_LT(fine.mean_signed, 0.4);
  EXPECT_LT(std::abs(fine.mean_signed - medium.mean_signed),
            std::abs(medium.mean_signed - coarse.mean_signed));
}

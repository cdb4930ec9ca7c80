// 2-D dam break against Martin and Moyce (1952), doc/validation.md §3: surge front Z = x/a
// against T = t √(2g/a) for their n² = 2 column (a wide, 2a high) against the left wall of a
// closed tank 6a × 4a; the front from the kernel fluid fraction one h above the bed
// (sph::surge_front_position).
//
// Bound on the signed lead, mean (Z − Z_table) over the 15 points: between 0.1 and 0.35, at
// a/Δx = 20 and 40, and changing by less than 0.1 between them. Measured here: +0.240 and
// +0.287 (an independent implementation of the same scheme: +0.22 and +0.28), +0.316 at
// a/Δx = 80 (tests/sph/dam_break_fine_test.cc). The lead does not shrink with resolution:
// it grows by 0.047 then 0.029, converging near +0.36 (Richardson). It is the scheme's, not
// the front measure's (WCSPH runs ahead of the experiment, whose column was not released
// instantly; doc/validation.md §3). A
// wrong kernel constant, sound speed or wall force moves the front by more than 0.3 and
// leaves the band.

#include <gtest/gtest.h>

#include "dam_break_setup.h"

using namespace seiche::sph;

TEST(DamBreak, FrontLeadsMartinMoyce)
{
  const auto coarse = test_support::martin_moyce_errors(20);
  const auto fine   = test_support::martin_moyce_errors(40);
  for (const auto &e : {coarse, fine})
    {
      EXPECT_GT(e.mean_signed, 0.1);
      EXPECT_LT(e.mean_signed, 0.35);
    }
  EXPECT_LT(std::abs(fine.mean_signed - coarse.mean_signed), 0.1);
}

#include <seiche/assessment/rainflow_counter.h>

#include <cmath>

namespace seiche::assessment
{
  std::vector<double> reversals(const std::vector<double> &series)
  {
    std::vector<double> r;
    for (const double x : series)
      {
        if (!r.empty() && x == r.back())
          continue;
        // Drop the last point when it lies between its neighbours (no reversal there).
        if (r.size() >= 2 && (r[r.size() - 1] - r[r.size() - 2]) * (x - r.back()) > 0)
          r.back() = x;
        else
          r.push_back(x);
      }
    return r;
  }

  std::vector<RainflowCycle> rainflow_count(const std::vector<double> &series)
  {
    std::vector<RainflowCycle> cycles;
    std::vector<double>        stack;
    // The first point of the history may still be on the stack (E1049 §5.4.4 step 4).
    std::size_t start = 0;
    const auto  add   = [&cycles](const double a, const double b, const double count) {
      cycles.push_back({std::abs(a - b), 0.5 * (a + b), count});
    };
    for (const double point : reversals(series))
      {
        stack.push_back(point);
        while (stack.size() - start >= 3)
          {
            const std::size_t n = stack.size();
            const double      x = std::abs(stack[n - 1] - stack[n - 2]);
            const double      y = std::abs(stack[n - 2] - stack[n - 3]);
            if (x < y)
              break;
            if (n - 3 == start)
              {
                // Y contains the starting point: a half cycle, and the start moves on.
                add(stack[n - 3], stack[n - 2], 0.5);
                ++start;
              }
            else
              {
                add(stack[n - 3], stack[n - 2], 1.0);
                stack.erase(stack.end() - 3, stack.end() - 1);
              }
          }
      }
    for (std::size_t i = start; i + 1 < stack.size(); ++i)
      add(stack[i], stack[i + 1], 0.5);
    return cycles;
  }
} // namespace seiche::assessment

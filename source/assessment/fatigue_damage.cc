#include <seiche/assessment/fatigue_damage.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace seiche::assessment
{
  void SnCurve::validate() const
  {
    const auto bad = [](const std::string &entry, const std::string &expected) {
      throw std::invalid_argument("parameter 'Fatigue/" + entry + "' must be " + expected);
    };
    if (!(cycles_1 > 0 && cycles_2 > cycles_1))
      bad("S-N points", "two points with 0 < N1 < N2");
    if (!(amplitude_1 > amplitude_2 && amplitude_2 > 0))
      bad("S-N points", "amplitudes falling with N (S1 > S2 > 0)");
    if (!(endurance_limit > 0 && endurance_limit <= amplitude_2 * (1 + 1e-12)))
      bad("Endurance limit", "positive and at most the second point's amplitude");
    if (!(ultimate_strength > amplitude_1))
      bad("Ultimate strength", "above the first point's amplitude");
  }

  double SnCurve::slope() const
  {
    return std::log(cycles_2 / cycles_1) / std::log(amplitude_1 / amplitude_2);
  }

  double SnCurve::cycles_to_failure(const double amplitude) const
  {
    if (amplitude <= endurance_limit)
      return std::numeric_limits<double>::infinity();
    return cycles_1 * std::pow(amplitude_1 / amplitude, slope());
  }

  double SnCurve::equivalent_amplitude(const double amplitude, const double mean) const
  {
    if (mean <= 0)
      return amplitude;
    if (mean >= ultimate_strength)
      return std::numeric_limits<double>::infinity();
    return amplitude / (1 - mean / ultimate_strength);
  }

  FatigueResult fatigue_damage(const std::vector<RainflowCycle> &cycles, const SnCurve &curve)
  {
    curve.validate();
    FatigueResult r;
    for (const auto &c : cycles)
      {
        const double sa = curve.equivalent_amplitude(c.amplitude(), c.mean);
        r.largest_amplitude = std::max(r.largest_amplitude, sa);
        r.damage += c.count / curve.cycles_to_failure(sa);
        r.n_cycles += c.count;
      }
    r.endurance_ratio = r.largest_amplitude / curve.endurance_limit;
    return r;
  }
} // namespace seiche::assessment

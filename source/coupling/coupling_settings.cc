#include <seiche/coupling/coupling_settings.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace seiche::coupling
{
  namespace
  {
    [[noreturn]] void bad(const std::string &entry, const std::string &expected, const double got)
    {
      throw std::invalid_argument("parameter 'Coupling/" + entry + "' must be " + expected +
                                  " (got " + std::to_string(got) + ")");
    }
  } // namespace

  unsigned CouplingSettings::steps_per_exchange() const
  {
    return static_cast<unsigned>(std::lround(exchange_interval / multibody_time_step));
  }

  double CouplingSettings::lag() const
  {
    return scheme == CouplingScheme::explicit_staggered ? exchange_interval : 0.;
  }

  void CouplingSettings::validate() const
  {
    if (!(multibody_time_step > 0))
      bad("Multibody time step", "positive", multibody_time_step);
    if (!(exchange_interval > 0))
      bad("Exchange interval", "positive", exchange_interval);
    const double ratio = exchange_interval / multibody_time_step;
    if (std::lround(ratio) < 1 || std::abs(ratio - std::lround(ratio)) > 1e-6 * ratio)
      bad("Exchange interval",
          "a whole multiple (1, 2, ...) of the multibody time step " +
            std::to_string(multibody_time_step) + " s",
          exchange_interval);
    if (max_iterations < 1)
      bad("Maximum iterations", ">= 1", max_iterations);
    if (!(tolerance > 0))
      bad("Tolerance", "positive", tolerance);
    if (!(initial_relaxation > 0 && initial_relaxation <= 1))
      bad("Initial relaxation", "in (0, 1]", initial_relaxation);
    if (!(moment_length > 0))
      bad("Moment length", "positive", moment_length);
    if (!(settling_time > 0))
      bad("Settling time", "positive", settling_time);
    if (!(settling_average > 0 && settling_average <= settling_time))
      bad("Settling average", "in (0, Settling time]", settling_average);
  }
} // namespace seiche::coupling

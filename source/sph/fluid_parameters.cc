#include <seiche/sph/fluid_parameters.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seiche::sph
{
  namespace
  {
    void require(const bool ok, const std::string &what, const double value)
    {
      if (!ok)
        throw std::invalid_argument("SPH parameter " + what + " (got " + std::to_string(value) +
                                    ")");
    }
  } // namespace

  void FluidParameters::validate() const
  {
    require(particle_spacing > 0 && std::isfinite(particle_spacing),
            "'particle spacing' must be positive", particle_spacing);
    require(smoothing_length_coefficient >= 0.5 && smoothing_length_coefficient <= 3,
            "'smoothing length coefficient' must lie in [0.5, 3]", smoothing_length_coefficient);
    require(reference_density > 0, "'reference density' must be positive", reference_density);
    require(speed_of_sound > 0 && std::isfinite(speed_of_sound),
            "'speed of sound' c0 must be positive", speed_of_sound);
    require(gamma >= 1, "'gamma' must be at least 1", gamma);
    require(delta >= 0 && delta <= 1, "'delta' must lie in [0, 1]", delta);
    require(alpha >= 0 && alpha <= 1, "'artificial viscosity alpha' must lie in [0, 1]", alpha);
    require(shifting_coefficient >= 0 && shifting_coefficient <= 10,
            "'shifting coefficient' must lie in [0, 10]", shifting_coefficient);
    require(shifting_surface_threshold >= 0 && shifting_surface_threshold < 3,
            "'shifting surface threshold' must lie in [0, 3) (0: automatic)",
            shifting_surface_threshold);
    require(cfl > 0 && cfl <= 1, "'CFL' must lie in (0, 1]", cfl);
    require(breadth > 0, "'breadth' must be positive", breadth);
    require(cells_per_support == 1 || cells_per_support == 2, "'cells per support' must be 1 or 2",
            cells_per_support);
    require(min_density_ratio > 0 && min_density_ratio < 1,
            "'minimum density ratio' must lie in (0, 1)", min_density_ratio);
    require(max_density_ratio > 1, "'maximum density ratio' must exceed 1", max_density_ratio);
    require(min_time_step_fraction > 0 && min_time_step_fraction < 1,
            "'minimum time step fraction' must lie in (0, 1)", min_time_step_fraction);
    require(penetration_tolerance > 0, "'penetration tolerance' must be positive",
            penetration_tolerance);
    require(wall_boundary == WallBoundary::dbc || wall_boundary == WallBoundary::mdbc,
            "'wall boundary' must be DBC or mDBC", double(static_cast<int>(wall_boundary)));
    require(max_excluded_fraction >= 0 && max_excluded_fraction < 1,
            "'maximum excluded fraction' must lie in [0, 1)", max_excluded_fraction);
  }

  std::string mach_number_warning(const double max_fluid_speed, const double speed_of_sound)
  {
    const double mach = max_fluid_speed / speed_of_sound;
    if (!(mach > max_mach_number))
      return {};
    std::ostringstream s;
    s << "Mach number " << mach << " (max |v| = " << max_fluid_speed << " m/s, c0 = "
      << speed_of_sound << " m/s) is above " << max_mach_number
      << ": the fluid is not weakly compressible, density errors ~ Ma^2; raise the speed of sound "
         "(Fluid/Speed of sound = auto flow, or a larger coefficient)";
    return s.str();
  }
} // namespace seiche::sph

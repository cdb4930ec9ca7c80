#include <seiche/fe/material.h>

#include <stdexcept>

namespace seiche::fe
{
  double IsotropicElasticMaterial::lambda() const
  {
    return youngs_modulus * poissons_ratio /
           ((1 + poissons_ratio) * (1 - 2 * poissons_ratio));
  }

  double IsotropicElasticMaterial::mu() const
  {
    return youngs_modulus / (2 * (1 + poissons_ratio));
  }

  void IsotropicElasticMaterial::check() const
  {
    auto fail = [this](const std::string &what) {
      throw std::invalid_argument("material '" + name + "': " + what);
    };
    if (!(youngs_modulus > 0))
      fail("Young's modulus must be positive (got " + std::to_string(youngs_modulus) + " Pa)");
    if (!(poissons_ratio > -1 && poissons_ratio < 0.5))
      fail("Poisson's ratio must lie in (-1, 0.5) (got " + std::to_string(poissons_ratio) +
           "); 0.5 is incompressible and needs a mixed formulation");
    if (!(density > 0))
      fail("density must be positive (got " + std::to_string(density) + " kg/m^3)");
    if (!(yield_strength > 0))
      fail("yield strength must be positive (got " + std::to_string(yield_strength) + " Pa)");
    if (!(ultimate_strength >= yield_strength))
      fail("ultimate strength must be at least the yield strength (got " +
           std::to_string(ultimate_strength) + " Pa < " + std::to_string(yield_strength) + " Pa)");
  }
} // namespace seiche::fe

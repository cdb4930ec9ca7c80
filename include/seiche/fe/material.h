// Linear isotropic elastic material with its strength data (e.g. 304 stainless steel).
#pragma once

#include <string>

namespace seiche::fe
{
  struct IsotropicElasticMaterial
  {
    std::string name             = "304 stainless steel";
    double      youngs_modulus   = 198.5e9; ///< E, Pa
    double      poissons_ratio   = 0.294;   ///< ν
    double      density          = 7900.0;  ///< ρ, kg/m³
    double      yield_strength   = 215e6;   ///< Pa
    double      ultimate_strength = 505e6;  ///< Pa

    /// Lamé's first parameter λ = Eν/((1+ν)(1−2ν)).
    double lambda() const;
    /// Shear modulus μ = E/(2(1+ν)).
    double mu() const;

    /// Throws std::invalid_argument naming the offending property when a value is
    /// non-physical (E ≤ 0, ν outside (−1, 0.5), ρ ≤ 0, strengths ≤ 0 or ultimate < yield).
    void check() const;
  };
} // namespace seiche::fe

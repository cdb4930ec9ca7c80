// Tait's equation of state of weakly compressible water (paper eq. 7):
// P = B [(ρ/ρ0)^γ − 1], B = c0² ρ0 / γ, and the sound speed c = c0 (ρ/ρ0)^((γ−1)/2).
#pragma once

#include <cmath>

namespace seiche::sph
{
  class TaitEquationOfState
  {
  public:
    TaitEquationOfState(const double rho0, const double c0, const double gamma = 7.)
      : rho0(rho0)
      , c0(c0)
      , gamma(gamma)
      , b(c0 * c0 * rho0 / gamma)
    {}

    double pressure(const double rho) const { return b * (std::pow(rho / rho0, gamma) - 1.); }

    double sound_speed(const double rho) const
    {
      return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.));
    }

    /// The density at which the pressure is p (inverse of eq. 7), e.g. for a hydrostatic
    /// initial field ρ = ρ0 (1 + ρ0 g (d − z) / B)^(1/γ).
    double density(const double p) const { return rho0 * std::pow(1. + p / b, 1. / gamma); }

    double rho0, c0, gamma, b;
  };
} // namespace seiche::sph

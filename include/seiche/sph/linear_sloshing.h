// Linear potential theory of sloshing in a rectangular tank of length L and still-water depth d
// (Faltinsen and Timokha 2009, "Sloshing", ch. 5; doc/validation.md §2): the natural
// frequencies of the transverse modes and the horizontal force of a small forced sway.
#pragma once

#include <seiche/base/physical_constants.h>

#include <cmath>

namespace seiche::sph
{
  /// ω_n = √(g k_n tanh(k_n d)), k_n = nπ/L (rad/s).
  inline double linear_sloshing_frequency(const unsigned n, const double length, const double depth,
                                          const double g = physical_constants::gravity)
  {
    const double k = n * M_PI / length;
    return std::sqrt(g * k * std::tanh(k * depth));
  }

  /// The bracket of the first-harmonic horizontal force of a sway x = A sin ωt,
  /// F = m A ω² [1 + Σ_{n odd} (m_n/m) ω²/(ω_n² − ω²)], with the sloshing masses
  /// m_n/m = 8 tanh(k_n d)/((nπ)² k_n d) (m the fluid mass), summed to n < n_max.
  inline double sway_force_amplification(const double length, const double depth, const double omega,
                                         const double g = physical_constants::gravity,
                                         const unsigned n_max = 200)
  {
    double bracket = 1.;
    for (unsigned n = 1; n < n_max; n += 2)
      {
        const double k  = n * M_PI / length;
        const double wn = linear_sloshing_frequency(n, length, depth, g);
        bracket += 8. * std::tanh(k * depth) / (std::pow(n * M_PI, 2) * k * depth) * omega * omega /
                   (wn * wn - omega * omega);
      }
    return bracket;
  }
} // namespace seiche::sph

// Kirsch's plate with a circular hole (Kirsch 1898; Timoshenko & Goodier §35): a plate under
// remote tension S along x with a hole of radius a carries, in plane stress,
//
//   σ_xx = S [1 − a²/r² (3/2 cos 2θ + cos 4θ) + 3/2 a⁴/r⁴ cos 4θ]
//   σ_yy = S [  − a²/r² (1/2 cos 2θ − cos 4θ) − 3/2 a⁴/r⁴ cos 4θ]
//   σ_xy = S [  − a²/r² (1/2 sin 2θ + sin 4θ) + 3/2 a⁴/r⁴ sin 4θ]
//
// (σ_θθ = 3S at θ = ±90°, doc/validation.md §4). Prescribing σ·n of this field on the outer
// edges of a finite quarter plate, with the hole free and symmetry supports on x = 0 and
// y = 0, makes it the exact solution of the finite problem.
#pragma once

#include <array>
#include <cmath>

namespace seiche::testing
{
  /// Kirsch's stress (σ_xx, σ_yy, σ_xy) at (x, y) for hole radius a and remote stress S.
  inline std::array<double, 3> kirsch_stress(const double x, const double y, const double a,
                                             const double S)
  {
    const double r2 = x * x + y * y, t = std::atan2(y, x);
    const double q2 = a * a / r2, q4 = q2 * q2;
    const double c2 = std::cos(2 * t), c4 = std::cos(4 * t);
    const double s2 = std::sin(2 * t), s4 = std::sin(4 * t);
    return {{S * (1 - q2 * (1.5 * c2 + c4) + 1.5 * q4 * c4),
             S * (-q2 * (0.5 * c2 - c4) - 1.5 * q4 * c4),
             S * (-q2 * (0.5 * s2 + s4) + 1.5 * q4 * s4)}};
  }
} // namespace seiche::testing

// Smoothing kernels of support 2h. The solver only needs W(q) and the gradient factor
// F(q) = (dW/dr)/r, so that ∇_i W_ij = F(q) r_ij with r_ij = r_i − r_j; both are written
// branch-free in float so the pair loop vectorises.
#pragma once

#include <cmath>


namespace seiche::sph
{
  inline constexpr double pi = 3.14159265358979323846;

  enum class KernelType
  {
    wendland,
    cubic_spline
  };

  /// Wendland's quintic C2 kernel (Wendland 1995), the paper's "Quintic kernel [27]" and the
  /// DualSPHysics default: W = α_D (1 − q/2)⁴ (2q + 1), q = r/h < 2.
  template <int dim>
  class WendlandKernel
  {
  public:
    explicit WendlandKernel(const double h)
      : h(h)
      , alpha_d(dim == 2 ? 7. / (4. * pi * h * h)
                         : 21. / (16. * pi * h * h * h))
    {}

    double support_radius() const { return 2. * h; }

    float value(const float q) const
    {
      const float s  = q < 2.f ? 1.f - 0.5f * q : 0.f;
      const float s2 = s * s;
      return float(alpha_d) * s2 * s2 * (2.f * q + 1.f);
    }

    /// (dW/dr)/r: dW/dq = −5 q α_D (1 − q/2)³, divided by h (dr) and by r = q h.
    float gradient_factor(const float q) const
    {
      const float s = q < 2.f ? 1.f - 0.5f * q : 0.f;
      return float(-5. * alpha_d / (h * h)) * s * s * s;
    }

    double h;
    double alpha_d;
  };

  /// Cubic B-spline (Monaghan and Lattanzio 1985), support 2h, for comparison.
  template <int dim>
  class CubicSplineKernel
  {
  public:
    explicit CubicSplineKernel(const double h)
      : h(h)
      , alpha_d(dim == 2 ? 10. / (7. * pi * h * h)
                         : 1. / (pi * h * h * h))
    {}

    double support_radius() const { return 2. * h; }

    float value(const float q) const
    {
      const float a = 2.f - q;
      const float inner = 1.f - 1.5f * q * q + 0.75f * q * q * q;
      const float outer = q < 2.f ? 0.25f * a * a * a : 0.f;
      return float(alpha_d) * (q < 1.f ? inner : outer);
    }

    float gradient_factor(const float q) const
    {
      const float a     = 2.f - q;
      const float inner = -3.f + 2.25f * q;
      const float outer = q < 2.f ? -0.75f * a * a / (q > 1.f ? q : 1.f) : 0.f;
      return float(alpha_d / (h * h)) * (q < 1.f ? inner : outer);
    }

    double h;
    double alpha_d;
  };
} // namespace seiche::sph

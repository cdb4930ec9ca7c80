// Smoothing kernels of support 2h. The solver only needs W(q) and the gradient factor
// F(q) = (dW/dr)/r, so that ∇_i W_ij = F(q) r_ij with r_ij = r_i − r_j; both are written
// branch-free, in the floating-point type of the pair loop (float), so that it vectorises.
#pragma once

#include <algorithm>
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

    template <class Real>
    Real value(const Real q) const
    {
      const Real s  = std::max(Real(1) - Real(0.5) * q, Real(0));
      const Real s2 = s * s;
      return Real(alpha_d) * s2 * s2 * (Real(2) * q + Real(1));
    }

    /// (dW/dr)/r: dW/dq = −5 q α_D (1 − q/2)³, divided by h (dr) and by r = q h.
    template <class Real>
    Real gradient_factor(const Real q) const
    {
      const Real s = std::max(Real(1) - Real(0.5) * q, Real(0));
      return Real(-5. * alpha_d / (h * h)) * s * s * s;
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

    template <class Real>
    Real value(const Real q) const
    {
      const Real a     = Real(2) - q;
      const Real inner = Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q;
      const Real outer = q < Real(2) ? Real(0.25) * a * a * a : Real(0);
      return Real(alpha_d) * (q < Real(1) ? inner : outer);
    }

    template <class Real>
    Real gradient_factor(const Real q) const
    {
      const Real a     = Real(2) - q;
      const Real inner = Real(-3) + Real(2.25) * q;
      const Real outer = q < Real(2) ? Real(-0.75) * a * a / (q > Real(1) ? q : Real(1)) : Real(0);
      return Real(alpha_d / (h * h)) * (q < Real(1) ? inner : outer);
    }

    double h;
    double alpha_d;
  };
} // namespace seiche::sph

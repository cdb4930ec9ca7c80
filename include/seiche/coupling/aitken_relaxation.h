// Aitken's dynamic relaxation of a fixed-point iteration x = G(x) (Irons and Tuck 1969;
// Küttler and Wall 2008, eq. 44): with the residual r_k = G(x_k) − x_k,
//   x_{k+1} = x_k + ω_k r_k,   ω_k = −ω_{k−1} r_{k−1}ᵀ(r_k − r_{k−1}) / |r_k − r_{k−1}|²,
// ω_0 given. It turns the divergent Gauss–Seidel iteration of a light body in a heavy fluid
// (the added-mass instability) into a convergent one.
#pragma once

#include <Eigen/Dense>

namespace seiche::coupling
{
  class AitkenRelaxation
  {
  public:
    explicit AitkenRelaxation(double initial_relaxation);

    /// Start a new window (the factor goes back to ω_0).
    void reset();

    /// The next iterate from the current one and its residual G(x) − x.
    Eigen::VectorXd next(const Eigen::VectorXd &x, const Eigen::VectorXd &residual);

    double factor() const { return omega; }

  private:
    double          omega_0;
    double          omega;
    Eigen::VectorXd previous_residual;
  };
} // namespace seiche::coupling

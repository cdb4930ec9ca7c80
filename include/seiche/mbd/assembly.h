// Assembly of body-level contributions into the system vectors and the sparse iteration
// matrix. Force elements add generalised forces f and their tangents K = −∂f/∂q, C = −∂f/∂w;
// the assembly scales them by the integrator's factors (β′ for K, γ′ for C, paper eq. 11 with
// the Newmark relations), so one triplet list holds M + γ′C + β′K directly.
#pragma once

#include <seiche/mbd/body.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <vector>

namespace seiche::mbd
{
  class ForceAssembly
  {
  public:
    ForceAssembly(unsigned n_unknowns, double stiffness_factor, double damping_factor,
                  bool with_tangent);

    void add_force(const Body &body, const Eigen::Ref<const Eigen::VectorXd> &f);

    /// Tangent block of the forces on `row` with respect to the coordinates (K) and
    /// velocities (C) of `column`; either may be empty.
    void add_tangent(const Body &row, const Body &column,
                     const Eigen::Ref<const Eigen::MatrixXd> &K,
                     const Eigen::Ref<const Eigen::MatrixXd> &C);

    bool with_tangent() const { return tangent; }

    Eigen::VectorXd                     force;
    std::vector<Eigen::Triplet<double>> triplets;

  private:
    double k_factor;
    double c_factor;
    bool   tangent;
  };

  class ConstraintAssembly
  {
  public:
    explicit ConstraintAssembly(unsigned n_equations) : residual(Eigen::VectorXd::Zero(n_equations)) {}

    /// Jacobian block ∂Φ/∂w of equations first_row… with respect to `body`.
    void add_jacobian(unsigned first_row, const Body &body,
                      const Eigen::Ref<const Eigen::MatrixXd> &block);

    Eigen::VectorXd                     residual;
    std::vector<Eigen::Triplet<double>> triplets;
  };
} // namespace seiche::mbd

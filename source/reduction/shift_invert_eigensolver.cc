#include <seiche/reduction/shift_invert_eigensolver.h>

#include <deal.II/lac/arpack_solver.h>
#include <deal.II/lac/vector.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace seiche::reduction
{
  namespace
  {
    using Vector = dealii::Vector<double>;

    Eigen::Map<const Eigen::VectorXd> view(const Vector &v)
    {
      return {v.begin(), static_cast<Eigen::Index>(v.size())};
    }
    Eigen::Map<Eigen::VectorXd> view(Vector &v)
    {
      return {v.begin(), static_cast<Eigen::Index>(v.size())};
    }

    /// y = A x for ARPACK's reverse communication.
    struct MatrixOperator
    {
      const SparseMatrix &matrix;
      void vmult(Vector &dst, const Vector &src) const { view(dst) = matrix * view(src); }
    };

    /// y = (K − σ M)⁻¹ x.
    template <typename Factorisation>
    struct InverseOperator
    {
      const Factorisation &factorisation;
      void vmult(Vector &dst, const Vector &src) const
      {
        view(dst) = factorisation.solve(view(src));
      }
    };
  } // namespace

  ShiftInvertEigensolver::ShiftInvertEigensolver(const SparseMatrix &stiffness,
                                                 const SparseMatrix &mass, const double shift)
    : stiffness(stiffness), mass(mass), sigma(shift)
  {
    if (stiffness.rows() != mass.rows() || stiffness.rows() == 0)
      throw std::invalid_argument("eigenproblem: stiffness and mass matrices of sizes " +
                                  std::to_string(stiffness.rows()) + " and " +
                                  std::to_string(mass.rows()));
    const SparseMatrix shifted = stiffness - shift * mass;
    factorisation.compute(shifted);
    if (factorisation.info() != Eigen::Success)
      throw std::runtime_error("eigenproblem: K − σ M (σ = " + std::to_string(shift) +
                               ") is not positive definite; the shift must lie below the "
                               "lowest eigenvalue");
  }

  EigenPairs ShiftInvertEigensolver::solve(const unsigned int n, const double tolerance) const
  {
    const auto size = static_cast<unsigned int>(stiffness.rows());
    if (n == 0)
      return {Eigen::VectorXd(0), Eigen::MatrixXd(size, 0)};
    if (n >= size)
      throw std::invalid_argument("eigenproblem: " + std::to_string(n) +
                                  " eigenpairs asked of a problem with " +
                                  std::to_string(size) + " DOFs");

    Eigen::VectorXd lambda(n);
    Eigen::MatrixXd x(size, n);
    // Lanczos vectors: ARPACK needs more than 2n + 1 and fewer than the problem size.
    const unsigned int n_lanczos = std::max(2 * n + 2, n + 20);
    if (n_lanczos < size)
      {
        dealii::SolverControl control(1000, tolerance);
        dealii::ArpackSolver::AdditionalData data(
          n_lanczos, dealii::ArpackSolver::largest_magnitude, /*symmetric=*/true);
        dealii::ArpackSolver arpack(control, data);
        arpack.set_shift(sigma);
        std::vector<std::complex<double>> values(n);
        std::vector<Vector>               vectors(n, Vector(size));
        const MatrixOperator              K{stiffness}, M{mass};
        const InverseOperator<decltype(factorisation)> inverse{factorisation};
        arpack.solve(K, M, inverse, values, vectors, n);
        for (unsigned int j = 0; j < n; ++j)
          {
            lambda[j] = values[j].real();
            x.col(j)  = view(vectors[j]);
          }
      }
    else
      {
        // Too small for Lanczos (coarse test meshes): dense generalised eigensolver.
        const Eigen::MatrixXd K_dense = stiffness, M_dense = mass;
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(K_dense, M_dense);
        lambda = dense.eigenvalues().head(n);
        x      = dense.eigenvectors().leftCols(n);
      }

    // Ascending order, mass normalisation, and the residual check that 9.4's ArpackSolver
    // does not do in a Release build.
    std::vector<unsigned int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](unsigned int a, unsigned int b) { return lambda[a] < lambda[b]; });
    EigenPairs pairs{Eigen::VectorXd(n), Eigen::MatrixXd(size, n)};
    for (unsigned int j = 0; j < n; ++j)
      {
        Eigen::VectorXd v = x.col(order[j]);
        const double    l = lambda[order[j]];
        const double    m = v.dot(mass * v);
        if (!(m > 0))
          throw std::runtime_error("eigenproblem: eigenvector " + std::to_string(j) +
                                   " has no mass (the eigensolver did not converge)");
        v /= std::sqrt(m);
        const Eigen::VectorXd Kv = stiffness * v, Mv = mass * v;
        // Relative to the scale of the shifted operator, so that rigid-body modes (λ ≈ 0,
        // K v ≈ 0) are judged too.
        const double residual =
          (Kv - l * Mv).norm() / (Kv.norm() + (std::abs(l) + std::abs(sigma)) * Mv.norm());
        if (!(residual < 1e-6))
          throw std::runtime_error("eigenproblem: eigenpair " + std::to_string(j) +
                                   " did not converge (relative residual " +
                                   std::to_string(residual) + ")");
        pairs.eigenvalues[j]     = l;
        pairs.eigenvectors.col(j) = v;
      }
    return pairs;
  }

  Eigen::MatrixXd ShiftInvertEigensolver::solve_stiffness(const Eigen::MatrixXd &b,
                                                          const double tolerance) const
  {
    Eigen::MatrixXd x = factorisation.solve(b);
    for (unsigned int iteration = 0; iteration < 30; ++iteration)
      {
        const Eigen::MatrixXd r = b - stiffness * x;
        if (r.norm() <= tolerance * b.norm())
          return x;
        x += factorisation.solve(r);
      }
    throw std::runtime_error("static solve: iterative refinement on K − σ M did not converge "
                             "(K singular, or the shift too large)");
  }
} // namespace seiche::reduction

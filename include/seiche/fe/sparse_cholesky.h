// Sparse direct solution of symmetric positive definite systems by CHOLMOD's supernodal
// Cholesky (SuiteSparse, through Eigen), shared by the static solver (the condensed system of a
// model with rigid couplings, factorised once for every load case) and the reduction (the
// shift-invert factorisation of its eigensolver). CHOLMOD chooses the fill-reducing ordering
// (AMD or METIS) and runs the supernodal updates in BLAS-3.
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <string>

namespace dealii::TrilinosWrappers
{
  class SparseMatrix;
}

namespace seiche::fe
{
  using EigenSparseMatrix = Eigen::SparseMatrix<double>;

  /// The Trilinos matrix as an Eigen one (its nonzero entries; only i ≥ j with `lower_only`,
  /// which is all a Cholesky factorisation of a symmetric matrix reads). Reads Epetra's row
  /// views: deal.II's entry iterator copies every row it visits and takes minutes at 3e5 DoFs.
  EigenSparseMatrix to_eigen(const dealii::TrilinosWrappers::SparseMatrix &A,
                             bool                                          lower_only = false);

  class SparseCholesky
  {
  public:
    /// Factorise A (its lower triangle is read). Throws naming `what` when A is not positive
    /// definite.
    SparseCholesky(const EigenSparseMatrix &A, const std::string &what);

    /// A⁻¹ b, column by column.
    Eigen::MatrixXd solve(const Eigen::MatrixXd &b) const { return factorisation.solve(b); }

    /// Nonzeros of the Cholesky factor L (memory: about 12 bytes each).
    double factor_nonzeros() const;

  private:
    Eigen::CholmodSupernodalLLT<EigenSparseMatrix, Eigen::Lower> factorisation;
  };
} // namespace seiche::fe

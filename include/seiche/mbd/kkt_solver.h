// The sparse saddle-point (KKT) matrix of paper eq. 11, [S Φ_qᵀ; Φ_q 0], factorised by
// Eigen's SparseLU. The symbolic analysis is kept while the sparsity pattern does not change.
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <vector>

namespace seiche::mbd
{
  class KktSolver
  {
  public:
    /// Assemble from the triplets of S (n × n) and of Φ_q (m × n, rows counted from 0) and
    /// factorise; returns false when the matrix is singular.
    bool factorize(unsigned n, unsigned m, const std::vector<Eigen::Triplet<double>> &S,
                   const std::vector<Eigen::Triplet<double>> &B);

    Eigen::VectorXd solve(const Eigen::VectorXd &rhs) const { return lu.solve(rhs); }

    unsigned n_factorizations() const { return count; }

  private:
    Eigen::SparseMatrix<double>                                     matrix;
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    std::vector<Eigen::Triplet<double>>                             all;
    Eigen::Index analysed_nnz = -1;
    unsigned     count        = 0;
  };
} // namespace seiche::mbd

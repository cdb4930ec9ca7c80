#include <seiche/fe/sparse_cholesky.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <Epetra_CrsMatrix.h>

#include <stdexcept>
#include <vector>

namespace seiche::fe
{
  EigenSparseMatrix to_eigen(const dealii::TrilinosWrappers::SparseMatrix &A, const bool lower_only)
  {
    const Epetra_CrsMatrix             &E = A.trilinos_matrix();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(lower_only ? E.NumMyNonzeros() / 2 + E.NumMyRows() : E.NumMyNonzeros());
    for (int row = 0; row < E.NumMyRows(); ++row)
      {
        int     n       = 0;
        double *values  = nullptr;
        int    *columns = nullptr;
        E.ExtractMyRowView(row, n, values, columns);
        const auto i = E.RowMap().GID(row);
        for (int j = 0; j < n; ++j)
          {
            const auto column = E.ColMap().GID(columns[j]);
            if (values[j] != 0 && (!lower_only || column <= i))
              entries.emplace_back(i, column, values[j]);
          }
      }
    EigenSparseMatrix B(A.m(), A.n());
    B.setFromTriplets(entries.begin(), entries.end());
    return B;
  }

  SparseCholesky::SparseCholesky(const EigenSparseMatrix &A, const std::string &what)
  {
    factorisation.compute(A);
    if (factorisation.info() != Eigen::Success)
      throw std::runtime_error(what + " is not positive definite: its Cholesky factorisation "
                               "failed");
  }

  double SparseCholesky::factor_nonzeros() const
  {
    // The supernodal factor stores dense blocks; CHOLMOD's count of L's entries.
    auto &factor = const_cast<Eigen::CholmodSupernodalLLT<EigenSparseMatrix, Eigen::Lower> &>(
                     factorisation).cholmod();
    return factor.lnz;
  }
} // namespace seiche::fe

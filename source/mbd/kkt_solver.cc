#include <seiche/mbd/kkt_solver.h>

namespace seiche::mbd
{
  bool KktSolver::factorize(const unsigned n, const unsigned m,
                            const std::vector<Eigen::Triplet<double>> &S,
                            const std::vector<Eigen::Triplet<double>> &B)
  {
    all.clear();
    all.reserve(S.size() + 2 * B.size());
    all.insert(all.end(), S.begin(), S.end());
    for (const auto &t : B)
      {
        all.emplace_back(n + t.row(), t.col(), t.value());
        all.emplace_back(t.col(), n + t.row(), t.value());
      }
    matrix.resize(n + m, n + m);
    matrix.setFromTriplets(all.begin(), all.end());
    matrix.makeCompressed();
    if (matrix.nonZeros() != analysed_nnz)
      {
        lu.analyzePattern(matrix);
        analysed_nnz = matrix.nonZeros();
      }
    lu.factorize(matrix);
    ++count;
    return lu.info() == Eigen::Success;
  }
} // namespace seiche::mbd

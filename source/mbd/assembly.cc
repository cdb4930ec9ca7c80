#include <seiche/mbd/assembly.h>

// Explicit zeros are kept: the sparsity pattern then stays the same from one Newton iteration
// to the next, so the sparse LU's symbolic analysis is done once.
namespace seiche::mbd
{
  ForceAssembly::ForceAssembly(const unsigned n_unknowns, const double stiffness_factor,
                               const double damping_factor, const bool with_tangent)
    : force(Eigen::VectorXd::Zero(n_unknowns))
    , k_factor(stiffness_factor)
    , c_factor(damping_factor)
    , tangent(with_tangent)
  {}

  void ForceAssembly::add_force(const Body &body, const Eigen::Ref<const Eigen::VectorXd> &f)
  {
    if (body.is_fixed())
      return;
    force.segment(body.first_dof(), f.size()) += f;
  }

  void ForceAssembly::add_tangent(const Body &row, const Body &column,
                                  const Eigen::Ref<const Eigen::MatrixXd> &K,
                                  const Eigen::Ref<const Eigen::MatrixXd> &C)
  {
    if (!tangent || row.is_fixed() || column.is_fixed())
      return;
    const Eigen::Index rows = K.size() > 0 ? K.rows() : C.rows();
    const Eigen::Index cols = K.size() > 0 ? K.cols() : C.cols();
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i)
        {
          double value = 0;
          if (K.size() > 0)
            value += k_factor * K(i, j);
          if (C.size() > 0)
            value += c_factor * C(i, j);
          triplets.emplace_back(row.first_dof() + i, column.first_dof() + j, value);
        }
  }

  void ConstraintAssembly::add_jacobian(const unsigned first_row, const Body &body,
                                        const Eigen::Ref<const Eigen::MatrixXd> &block)
  {
    if (body.is_fixed())
      return;
    for (Eigen::Index j = 0; j < block.cols(); ++j)
      for (Eigen::Index i = 0; i < block.rows(); ++i)
        triplets.emplace_back(first_row + i, body.first_dof() + j, block(i, j));
  }
} // namespace seiche::mbd

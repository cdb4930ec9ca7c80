#include <seiche/reduction/reduced_model.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace seiche::reduction
{
  namespace
  {
    Eigen::Matrix3d skew(const Eigen::Vector3d &a)
    {
      Eigen::Matrix3d s;
      s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
      return s;
    }

    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>
    solve_dense(const Eigen::MatrixXd &K, const Eigen::MatrixXd &M)
    {
      // Symmetrise: Tᵀ K T carries round-off asymmetry of order 1e-16 ‖K̂‖.
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
        0.5 * (K + K.transpose()), 0.5 * (M + M.transpose()));
      if (solver.info() != Eigen::Success)
        throw std::runtime_error("reduced eigenproblem: M̂ is not positive definite");
      return solver;
    }
  } // namespace

  double frequency_Hz(const double eigenvalue)
  {
    return std::sqrt(std::max(eigenvalue, 0.0)) / (2 * M_PI);
  }

  Eigen::MatrixXd rigid_vectors(const std::array<Eigen::Vector3d, 2> &nodes,
                                const Eigen::Vector3d &reference, const unsigned int n_modes)
  {
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(12 + n_modes, 6);
    for (unsigned int s = 0; s < 2; ++s)
      {
        // u_s = v + ω × r = v − [r]× ω
        R.block<3, 3>(6 * s, 0).setIdentity();
        R.block<3, 3>(6 * s, 3) = -skew(nodes[s] - reference);
        R.block<3, 3>(6 * s + 3, 3).setIdentity();
      }
    return R;
  }

  RigidBodyInertia rigid_body_inertia(const Eigen::MatrixXd &M_hat,
                                      const std::array<Eigen::Vector3d, 2> &nodes,
                                      const Eigen::Vector3d &reference)
  {
    const Eigen::MatrixXd R = rigid_vectors(nodes, reference, M_hat.rows() - 12);
    RigidBodyInertia      inertia;
    inertia.rigid_mass_matrix = R.transpose() * M_hat * R;
    const auto &Mrr           = inertia.rigid_mass_matrix;
    inertia.mass              = Mrr.block<3, 3>(0, 0).trace() / 3;
    // Lower-left block m [c]×.
    const Eigen::Matrix3d mc = Mrr.block<3, 3>(3, 0);
    const Eigen::Vector3d c(mc(2, 1), mc(0, 2), mc(1, 0));
    const Eigen::Vector3d c_rel = c / inertia.mass;
    inertia.center_of_mass      = reference + c_rel;
    inertia.inertia_about_center_of_mass =
      Mrr.block<3, 3>(3, 3) -
      inertia.mass * (c_rel.squaredNorm() * Eigen::Matrix3d::Identity() - c_rel * c_rel.transpose());
    return inertia;
  }

  std::vector<double> reduced_frequencies_Hz(const Eigen::MatrixXd &K_hat,
                                             const Eigen::MatrixXd &M_hat,
                                             const bool bottom_held, const unsigned int n)
  {
    const Eigen::Index start = bottom_held ? 6 : 0;
    const Eigen::Index size  = K_hat.rows() - start;
    const auto         solver =
      solve_dense(K_hat.bottomRightCorner(size, size), M_hat.bottomRightCorner(size, size));
    const unsigned int skip = bottom_held ? 0 : 6;
    std::vector<double> f;
    for (Eigen::Index j = skip; j < size && f.size() < n; ++j)
      f.push_back(frequency_Hz(solver.eigenvalues()[j]));
    return f;
  }

  Eigen::VectorXd free_eigenvalues(const Eigen::MatrixXd &K_hat, const Eigen::MatrixXd &M_hat)
  {
    return solve_dense(K_hat, M_hat).eigenvalues();
  }

  std::pair<Eigen::MatrixXd, Eigen::VectorXd>
  orthonormalised_basis(const Eigen::MatrixXd &K_hat, const Eigen::MatrixXd &M_hat)
  {
    const auto         solver = solve_dense(K_hat, M_hat);
    const Eigen::Index n      = K_hat.rows() - 6;
    Eigen::VectorXd    f(n);
    for (Eigen::Index j = 0; j < n; ++j)
      f[j] = frequency_Hz(solver.eigenvalues()[6 + j]);
    // Eigen normalises generalised eigenvectors to xᵀ M̂ x = 1 already.
    return {solver.eigenvectors().rightCols(n), f};
  }
} // namespace seiche::reduction

#include <seiche/coupling/aitken_relaxation.h>

#include <stdexcept>

namespace seiche::coupling
{
  AitkenRelaxation::AitkenRelaxation(const double initial_relaxation)
    : omega_0(initial_relaxation)
    , omega(initial_relaxation)
  {
    if (!(initial_relaxation > 0 && initial_relaxation <= 1))
      throw std::invalid_argument("Aitken relaxation: the initial factor must lie in (0, 1]");
  }

  void AitkenRelaxation::reset()
  {
    omega = omega_0;
    previous_residual.resize(0);
  }

  Eigen::VectorXd AitkenRelaxation::next(const Eigen::VectorXd &x, const Eigen::VectorXd &r)
  {
    if (previous_residual.size() == r.size())
      {
        const Eigen::VectorXd dr = r - previous_residual;
        const double          dd = dr.squaredNorm();
        if (dd > 0)
          omega = -omega * previous_residual.dot(dr) / dd;
      }
    previous_residual = r;
    return x + omega * r;
  }
} // namespace seiche::coupling

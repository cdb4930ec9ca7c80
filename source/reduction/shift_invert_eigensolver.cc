#include <seiche/reduction/shift_invert_eigensolver.h>

#include <deal.II/lac/arpack_solver.h>
#include <deal.II/lac/vector.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seiche::reduction
{
  namespace
  {
    using Vector = dealii::Vector<double>;
    using Apply  = std::function<Eigen::MatrixXd(const Eigen::MatrixXd &)>;

    Eigen::Map<const Eigen::VectorXd> view(const Vector &v)
    {
      return {v.begin(), static_cast<Eigen::Index>(v.size())};
    }
    Eigen::Map<Eigen::VectorXd> view(Vector &v)
    {
      return {v.begin(), static_cast<Eigen::Index>(v.size())};
    }

    double row_sum_norm(const SparseMatrix &A)
    {
      return (A.cwiseAbs() * Eigen::VectorXd::Ones(A.cols())).maxCoeff();
    }

    /// y = A x for ARPACK's reverse communication.
    struct MatrixOperator
    {
      const SparseMatrix &matrix;
      void vmult(Vector &dst, const Vector &src) const { view(dst) = matrix * view(src); }
    };

    /// y = (K − σ M)⁻¹ x, constrained where the model is.
    struct InverseOperator
    {
      const Apply &inverse;
      void vmult(Vector &dst, const Vector &src) const { view(dst) = inverse(view(src)); }
    };

    /// The n lowest eigenpairs of K x = λ M x on the subspace `null_space` spans (empty: all
    /// of it), given the shift-invert operator and, for the residual check, the projection
    /// that removes constraint forces.
    EigenPairs shift_invert_lanczos(const SparseMatrix &stiffness, const SparseMatrix &mass,
                                    const double sigma, const Apply &inverse,
                                    const std::function<Eigen::VectorXd(const Eigen::VectorXd &)> &project,
                                    const std::function<Eigen::MatrixXd()> &null_space,
                                    const unsigned int n_constraints, const unsigned int n,
                                    const double tolerance)
    {
      const auto size = static_cast<unsigned int>(stiffness.rows());
      if (n == 0)
        return {Eigen::VectorXd(0), Eigen::MatrixXd(size, 0)};
      if (n + n_constraints >= size)
        throw std::invalid_argument("eigenproblem: " + std::to_string(n) +
                                    " eigenpairs asked of a problem with " +
                                    std::to_string(size - n_constraints) + " free DOFs");

      const double norm_K = row_sum_norm(stiffness), norm_M = row_sum_norm(mass);
      // Backward error: relative to ‖K‖ + |λ| ‖M‖ (max row sums), since round-off in K v
      // alone is of order ε ‖K‖ ‖v‖, far above ε ‖K v‖ for the low modes.
      const auto relative_residual = [&](const Eigen::VectorXd &v, const double l) {
        return project(stiffness * v - l * (mass * v)).norm() /
               ((norm_K + std::abs(l) * norm_M) * v.norm());
      };
      Eigen::VectorXd lambda(n);
      Eigen::MatrixXd x(size, n);
      // Lanczos vectors: ARPACK needs more than 2n + 1 and fewer than the problem size.
      const unsigned int n_lanczos = std::max(2 * n + 2, n + 20);
      if (n_lanczos + n_constraints < size)
        {
          dealii::SolverControl control(1000, tolerance);
          dealii::ArpackSolver::AdditionalData data(
            n_lanczos, dealii::ArpackSolver::largest_magnitude, /*symmetric=*/true);
          dealii::ArpackSolver arpack(control, data);
          arpack.set_shift(sigma);
          std::vector<std::complex<double>> values(n);
          std::vector<Vector>               vectors(n, Vector(size));
          const MatrixOperator              K{stiffness}, M{mass};
          const InverseOperator             op{inverse};
          arpack.solve(K, M, op, values, vectors, n);
          for (unsigned int j = 0; j < n; ++j)
            x.col(j) = view(vectors[j]);
          // 9.4's ArpackSolver returns the Lanczos-basis Ritz vectors, not the purified ones
          // dseupd writes into Z (its shift-invert purification step), so their residuals in
          // K x − λ M x stay near 1e-6. One step of block inverse iteration followed by
          // Rayleigh–Ritz is that purification: X ← (K − σ M)⁻¹ M X, then the projected problem;
          // it is repeated (at most twice more) while a residual is above a tenth of the bound
          // checked below, since each step gains the factor (λ_j − σ) / (λ_(n+1) − σ).
          for (unsigned int step = 0; step < 3; ++step)
            {
              const Eigen::MatrixXd Y  = inverse(mass * x);
              const Eigen::MatrixXd KY = Y.transpose() * (stiffness * Y);
              const Eigen::MatrixXd MY = Y.transpose() * (mass * Y);
              Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(
                0.5 * (KY + KY.transpose()), 0.5 * (MY + MY.transpose()));
              lambda = ritz.eigenvalues();
              x      = Y * ritz.eigenvectors();
              double worst = 0;
              for (unsigned int j = 0; j < n; ++j)
                worst = std::max(worst, relative_residual(x.col(j), lambda[j]));
              if (worst < 1e-11)
                break;
            }
        }
      else
        {
          // Too small for Lanczos (coarse test meshes): dense generalised eigensolver on the
          // constraint null space Z.
          const Eigen::MatrixXd Z = null_space();
          const Eigen::MatrixXd K_dense = Z.transpose() * (stiffness * Z);
          const Eigen::MatrixXd M_dense = Z.transpose() * (mass * Z);
          Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(
            0.5 * (K_dense + K_dense.transpose()), 0.5 * (M_dense + M_dense.transpose()));
          lambda = dense.eigenvalues().head(n);
          x      = Z * dense.eigenvectors().leftCols(n);
        }

      // Ascending order, mass normalisation, and the residual check that 9.4's ArpackSolver
      // does not do in a Release build.
      std::vector<unsigned int> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(),
                [&](unsigned int a, unsigned int b) { return lambda[a] < lambda[b]; });
      EigenPairs   pairs{Eigen::VectorXd(n), Eigen::MatrixXd(size, n)};
      double       max_residual = 0;
      for (unsigned int j = 0; j < n; ++j)
        {
          Eigen::VectorXd v = x.col(order[j]);
          const double    l = lambda[order[j]];
          const double    m = v.dot(mass * v);
          if (!(m > 0))
            throw std::runtime_error("eigenproblem: eigenvector " + std::to_string(j) +
                                     " has no mass (the eigensolver did not converge)");
          v /= std::sqrt(m);
          const double residual = relative_residual(v, l);
          if (!(residual < 1e-10))
            throw std::runtime_error("eigenproblem: eigenpair " + std::to_string(j) + " of " +
                                     std::to_string(n) + " (" + std::to_string(size) + " DOFs, " +
                                     std::to_string(n_constraints) +
                                     " constraints) did not converge (relative residual " +
                                     (std::ostringstream() << residual).str() + ")");
          max_residual              = std::max(max_residual, residual);
          pairs.eigenvalues[j]      = l;
          pairs.eigenvectors.col(j) = v;
        }
      pairs.max_relative_residual = max_residual;
      return pairs;
    }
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
    factorisation = std::make_unique<fe::SparseCholesky>(
      shifted, "eigenproblem: K − σ M (σ = " + std::to_string(shift) +
                 ", the shift must lie below the lowest eigenvalue)");
  }

  EigenPairs ShiftInvertEigensolver::solve(const unsigned int n, const double tolerance) const
  {
    return BorderedModel(*this).solve(n, tolerance);
  }

  Eigen::MatrixXd ShiftInvertEigensolver::solve_stiffness(const Eigen::MatrixXd &b,
                                                          const double tolerance) const
  {
    return BorderedModel(*this).solve_stiffness(b, Eigen::MatrixXd(0, b.cols()), tolerance);
  }

  BorderedModel::BorderedModel(const ShiftInvertEigensolver &base, SparseMatrix stiffness_,
                               SparseMatrix mass_, Eigen::MatrixXd constraints)
    : base(base), stiffness(std::move(stiffness_)), mass(std::move(mass_)), G(std::move(constraints))
  {
    n = base.size();
    e = stiffness.rows() ? static_cast<unsigned int>(stiffness.rows()) - n : 0;
    c = static_cast<unsigned int>(G.rows());
    if (stiffness.rows() != mass.rows() || (stiffness.rows() && stiffness.rows() < n) ||
        (c > 0 && G.cols() != n))
      throw std::invalid_argument("bordered model: matrix sizes do not match the factorised "
                                  "model's " + std::to_string(n) + " DOFs");
    // Border columns: the extension's coupling to the base DOFs, then Gᵀ; D = diag(D_e, 0).
    const unsigned int m = e + c;
    C = Eigen::MatrixXd::Zero(n, m);
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(m, m);
    if (e > 0)
      {
        const SparseMatrix shifted = stiffness - base.shift() * mass;
        C.leftCols(e)         = Eigen::MatrixXd(shifted.block(0, n, n, e));
        D.topLeftCorner(e, e) = Eigen::MatrixXd(shifted.block(n, n, e, e));
      }
    if (c > 0)
      {
        C.rightCols(c)   = G.transpose();
        constraint_basis = Eigen::HouseholderQR<Eigen::MatrixXd>(G.transpose()).householderQ() *
                           Eigen::MatrixXd::Identity(n, c);
      }
    if (m == 0)
      return;
    Y                   = base.solve_shifted(C);
    Eigen::MatrixXd S   = D - C.transpose() * Y;
    S                   = 0.5 * (S + S.transpose()).eval();
    // Extension rows (stiffness) and constraint rows (1/area) differ by many orders of
    // magnitude: scale S symmetrically to a unit diagonal before the LU.
    scaling = S.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
    schur.compute(scaling.asDiagonal() * S * scaling.asDiagonal());
    if (!schur.isInvertible())
      throw std::runtime_error("bordered model: the constraints are dependent or the extended "
                               "model is singular");
  }

  Eigen::MatrixXd BorderedModel::solve_shifted(const Eigen::MatrixXd &r, const Eigen::MatrixXd &s,
                                               Eigen::MatrixXd *multipliers) const
  {
    if (c == 0)
      return eliminate(r, s, multipliers);
    // One step of iterative refinement: the Schur complement of the constraints,
    // −G (K − σ M)⁻¹ Gᵀ, is ill-conditioned (its rows weigh surface averages), and the
    // eigenvectors need G x = 0 to round-off.
    Eigen::MatrixXd mu;
    Eigen::MatrixXd x  = eliminate(r, s, &mu);
    const auto     &Kb = base.stiffness_matrix();
    const auto     &Mb = base.mass_matrix();
    Eigen::MatrixXd r1 = r;
    r1.topRows(n) -= Kb * x.topRows(n) - base.shift() * (Mb * x.topRows(n)) + C * [&] {
      Eigen::MatrixXd z(e + c, r.cols());
      z.topRows(e)    = x.bottomRows(e);
      z.bottomRows(c) = mu;
      return z;
    }();
    if (e > 0)
      {
        const SparseMatrix shifted_border = (stiffness - base.shift() * mass).bottomRows(e);
        r1.bottomRows(e) = r.bottomRows(e) - shifted_border * x;
      }
    const Eigen::MatrixXd s1 = s - G * x.topRows(n);
    Eigen::MatrixXd       dmu;
    x += eliminate(r1, s1, &dmu);
    if (multipliers)
      *multipliers = mu + dmu;
    return x;
  }

  Eigen::MatrixXd BorderedModel::eliminate(const Eigen::MatrixXd &r, const Eigen::MatrixXd &s,
                                           Eigen::MatrixXd *multipliers) const
  {
    const Eigen::MatrixXd y = base.solve_shifted(r.topRows(n));
    if (e + c == 0)
      {
        if (multipliers)
          *multipliers = Eigen::MatrixXd(0, r.cols());
        return y;
      }
    Eigen::MatrixXd rhs(e + c, r.cols());
    rhs.topRows(e)    = r.bottomRows(e);
    rhs.bottomRows(c) = s;
    rhs -= C.transpose() * y;
    const Eigen::MatrixXd z = scaling.asDiagonal() * schur.solve(scaling.asDiagonal() * rhs);
    Eigen::MatrixXd       x(n + e, r.cols());
    x.topRows(n)    = y - Y * z;
    x.bottomRows(e) = z.topRows(e);
    if (multipliers)
      *multipliers = z.bottomRows(c);
    return x;
  }

  Eigen::VectorXd BorderedModel::project_residual(const Eigen::VectorXd &r) const
  {
    if (c == 0)
      return r;
    Eigen::VectorXd p = r;
    p.head(n) -= constraint_basis * (constraint_basis.transpose() * r.head(n));
    return p;
  }

  EigenPairs BorderedModel::solve(const unsigned int n_pairs, const double tolerance) const
  {
    const Apply inverse = [this](const Eigen::MatrixXd &v) {
      return solve_shifted(v, Eigen::MatrixXd::Zero(c, v.cols()));
    };
    const auto null_space = [this]() {
      if (c == 0)
        return Eigen::MatrixXd(Eigen::MatrixXd::Identity(n + e, n + e));
      Eigen::MatrixXd Gt = Eigen::MatrixXd::Zero(n + e, c);
      Gt.topRows(n)      = G.transpose();
      const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Gt).householderQ();
      return Eigen::MatrixXd(Q.rightCols(n + e - c));
    };
    return shift_invert_lanczos(K(), M(), base.shift(), inverse,
                                [this](const Eigen::VectorXd &r) { return project_residual(r); },
                                null_space, c, n_pairs, tolerance);
  }

  Eigen::MatrixXd BorderedModel::solve_stiffness(const Eigen::MatrixXd &b, const Eigen::MatrixXd &g,
                                                 const double tolerance) const
  {
    Eigen::MatrixXd mu;
    Eigen::MatrixXd x = solve_shifted(b, g, &mu);
    const double    scale_g = g.norm();
    double          previous = std::numeric_limits<double>::infinity();
    for (unsigned int iteration = 0; iteration < 30; ++iteration)
      {
        Eigen::MatrixXd r = b - K() * x;
        if (c > 0)
          r.topRows(n) -= G.transpose() * mu;
        const Eigen::MatrixXd s = c > 0 ? Eigen::MatrixXd(g - G * x.topRows(n))
                                        : Eigen::MatrixXd(0, b.cols());
        // Relative to the forces in the balance (the load, or with b = 0 the constraint
        // forces) and to the prescribed constraint values.
        const double force_scale = std::max(b.norm(), (K() * x).norm());
        const double error = std::max(r.norm() / force_scale, scale_g > 0 ? s.norm() / scale_g : 0.0);
        // Converged, or stalled at the round-off of K x (of order ε ‖K‖ ‖x‖, which for a
        // field with small forces can exceed ε ‖K x‖ by a few orders).
        if (error <= tolerance || (error <= 1e3 * tolerance && error > 0.5 * previous))
          return x;
        previous = error;
        Eigen::MatrixXd dmu;
        x += solve_shifted(r, s, &dmu);
        mu += dmu;
      }
    throw std::runtime_error("static solve: iterative refinement on K − σ M did not converge "
                             "(K singular, or the shift too large)");
  }
} // namespace seiche::reduction

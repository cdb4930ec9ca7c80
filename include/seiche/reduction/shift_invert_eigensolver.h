// The lowest eigenpairs of a symmetric generalised eigenproblem K x = λ M x of a large sparse
// model, by shift-invert Lanczos: ARPACK (through deal.II's ArpackSolver) iterates on
// (K − σ M)⁻¹ M, with (K − σ M) factorised once by CHOLMOD's supernodal Cholesky.
//
// Why this route on deal.II 9.4: ArpackSolver takes any operator with vmult(), so the inverse
// can be a sparse direct factorisation of exactly the matrix we need (the interior block of a
// Craig–Bampton basis, or a model with rigid master DOFs), with no copy into PETSc matrices and
// no MPI set-up; a direct factorisation also makes the inner solves exact, which a Krylov
// inverse (AMG-CG) would not. The shift σ is slightly negative (notes.md: shift-invert at zero
// on a singular stiffness gave a spurious 0.03 Hz mode), so K − σ M is positive definite even
// for a free–free model, whose six rigid-body modes then appear at λ ≈ 0.
//
// 9.4's ArpackSolver reports failures through Assert only, which a Release build drops, so
// every returned pair is checked here against its residual ‖K x − λ M x‖.
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace seiche::reduction
{
  using SparseMatrix = Eigen::SparseMatrix<double>;

  struct EigenPairs
  {
    Eigen::VectorXd eigenvalues;  ///< λ = ω², ascending
    Eigen::MatrixXd eigenvectors; ///< columns, mass-normalised (xᵀ M x = 1)
  };

  class ShiftInvertEigensolver
  {
  public:
    /// Factorise K − σ M. Throws when it is not positive definite (σ not below the spectrum,
    /// or K with a negative eigenvalue).
    ShiftInvertEigensolver(const SparseMatrix &stiffness, const SparseMatrix &mass,
                           double shift);

    /// The n lowest eigenpairs (those nearest the shift from above).
    EigenPairs solve(unsigned int n, double tolerance = 1e-12) const;

    /// x = K⁻¹ b for a regular K, by iterative refinement on the shifted factorisation:
    /// x ← x + (K − σ M)⁻¹ (b − K x), whose error contracts by |σ| / (λ_min − σ) per step.
    Eigen::MatrixXd solve_stiffness(const Eigen::MatrixXd &b, double tolerance = 1e-13) const;

    double       shift() const { return sigma; }
    unsigned int size() const { return static_cast<unsigned int>(stiffness.rows()); }

  private:
    const SparseMatrix &stiffness;
    const SparseMatrix &mass;
    double              sigma;
    Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factorisation;
  };
} // namespace seiche::reduction

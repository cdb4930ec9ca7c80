// The lowest eigenpairs of a symmetric generalised eigenproblem K x = λ M x of a large sparse
// model, by shift-invert Lanczos: ARPACK (through deal.II's ArpackSolver) iterates on
// (K − σ M)⁻¹ M, with (K − σ M) factorised once by CHOLMOD's supernodal Cholesky
// (fe::SparseCholesky, which the static solver shares).
//
// Why this route on deal.II 9.4: ArpackSolver takes any operator with vmult(), so the inverse
// can be a sparse direct factorisation of exactly the matrix we need (the interior block of a
// Craig–Bampton basis, or a model with rigid master DOFs), with no copy into PETSc matrices and
// no MPI set-up; a direct factorisation also makes the inner solves exact, which a Krylov
// inverse (AMG-CG) would not. The shift σ is slightly negative (doc/field_notes.md: shift-invert
// at zero on a singular stiffness gave a spurious 0.03 Hz mode), so K − σ M is positive definite
// even for a free–free model, whose six rigid-body modes then appear at λ ≈ 0.
//
// One factorisation serves several models (BorderedModel): a model with a few more DOFs (the
// 6-DOF master nodes of rigid couplings) or a few linear constraints G x = 0 (the averaging
// couplings' W u = 0, by Lagrange multipliers) differs from the factorised one by a border of
// m ≤ 24 rows and columns, and
//
//     [B  C] [x]   [r]          y = B⁻¹ r,  S = D − Cᵀ B⁻¹ C  (m × m, formed once),
//     [Cᵀ D] [z] = [s]   by     z = S⁻¹ (s − Cᵀ y),  x = y − (B⁻¹ C) z
//
// (block elimination with the Schur complement; e.g. Benzi, Golub & Liesen, "Numerical solution
// of saddle point problems", Acta Numerica 14, 2005, §5 and §6). For constraints D = 0 and
// C = Gᵀ; the constrained shift-invert operator x = (B⁻¹ − Y S⁻¹ Yᵀ) M v maps into G x = 0 and
// is M-self-adjoint there, which is what ARPACK's mode 3 needs.
//
// 9.4's ArpackSolver reports failures through Assert only, which a Release build drops, so
// every returned pair is checked here against its residual ‖K x − λ M x‖ (for a constrained
// model, its part orthogonal to the constraint forces Gᵀ μ).
#pragma once

#include <seiche/fe/sparse_cholesky.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <memory>

namespace seiche::reduction
{
  using SparseMatrix = Eigen::SparseMatrix<double>;

  struct EigenPairs
  {
    Eigen::VectorXd eigenvalues;  ///< λ = ω², ascending
    Eigen::MatrixXd eigenvectors; ///< columns, mass-normalised (xᵀ M x = 1)
    /// Backward error max_j ‖K x_j − λ_j M x_j‖ / ((‖K‖ + |λ_j| ‖M‖) ‖x_j‖), checked < 1e-10
    double max_relative_residual = 0;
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

    /// (K − σ M)⁻¹ b.
    Eigen::MatrixXd solve_shifted(const Eigen::MatrixXd &b) const { return factorisation->solve(b); }

    double              shift() const { return sigma; }
    unsigned int        size() const { return static_cast<unsigned int>(stiffness.rows()); }
    const SparseMatrix &stiffness_matrix() const { return stiffness; }
    const SparseMatrix &mass_matrix() const { return mass; }

  private:
    const SparseMatrix &stiffness;
    const SparseMatrix &mass;
    double              sigma;
    std::unique_ptr<fe::SparseCholesky> factorisation;
  };

  /// A model that differs from the factorised one (n DOFs) by a small border: e extension DOFs
  /// appended after the n (`stiffness`, `mass` of size n + e whose leading n × n blocks are the
  /// factorised model's; empty matrices: no extension) and c constraints G x = 0 on the first n
  /// DOFs (`constraints`, c × n). Solves it through the base factorisation (see the file
  /// comment); the base must outlive it.
  class BorderedModel
  {
  public:
    BorderedModel(const ShiftInvertEigensolver &base, SparseMatrix stiffness = {},
                  SparseMatrix mass = {}, Eigen::MatrixXd constraints = {});

    /// The n lowest eigenpairs of K x = λ M x on G x = 0.
    EigenPairs solve(unsigned int n, double tolerance = 1e-12) const;

    /// x with K x + Gᵀ μ = b and G x = g (columns of b: n + e rows; of g: c rows), by
    /// iterative refinement on the shifted bordered solve; its error contracts by
    /// |σ| / (λ_min − σ) per step, λ_min the lowest eigenvalue on G x = 0.
    Eigen::MatrixXd solve_stiffness(const Eigen::MatrixXd &b, const Eigen::MatrixXd &g,
                                    double tolerance = 1e-13) const;

    unsigned int        size() const { return static_cast<unsigned int>(K().rows()); }
    const SparseMatrix &K() const { return stiffness.rows() ? stiffness : base.stiffness_matrix(); }
    const SparseMatrix &M() const { return mass.rows() ? mass : base.mass_matrix(); }

  private:
    /// [x; z] = [B C; Cᵀ D]⁻¹ [r; s]; returns x and, in `multipliers`, the last c of z.
    Eigen::MatrixXd solve_shifted(const Eigen::MatrixXd &r, const Eigen::MatrixXd &s,
                                  Eigen::MatrixXd *multipliers = nullptr) const;
    /// One block elimination, without refinement.
    Eigen::MatrixXd eliminate(const Eigen::MatrixXd &r, const Eigen::MatrixXd &s,
                              Eigen::MatrixXd *multipliers) const;
    /// r minus its part along the constraint forces (range of Gᵀ).
    Eigen::VectorXd project_residual(const Eigen::VectorXd &r) const;

    const ShiftInvertEigensolver &base;
    SparseMatrix                  stiffness, mass;
    Eigen::MatrixXd               G;
    unsigned int                  n = 0, e = 0, c = 0;
    Eigen::MatrixXd               C, Y;     ///< border columns and B⁻¹ C, n × (e + c)
    Eigen::VectorXd               scaling;  ///< symmetric diagonal scaling of S
    Eigen::FullPivLU<Eigen::MatrixXd> schur; ///< of the scaled S
    Eigen::MatrixXd               constraint_basis; ///< orthonormal basis of range(Gᵀ), n × c
  };
} // namespace seiche::reduction

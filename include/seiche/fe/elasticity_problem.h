// Linear elastostatics on a gmsh (or deal.II) mesh, after deal.II's step-8, with the solver
// and bookkeeping a production code needs:
//  - tetrahedra (FE_SimplexP, MappingFE) or hexahedra (FE_Q, MappingQ) of degree 1 or 2;
//  - assembly in parallel with WorkStream of the stiffness matrix with the supports and
//    couplings condensed (for the solves), and without them only where a caller needs K itself
//    (the reduction); reactions K u − f are summed cell by cell on the surface's cells;
//  - CG preconditioned with Trilinos ML aggregation AMG given the rigid-body modes
//    (3 translations + 3 rotations in 3-D) built from the DoF support points, since 9.4 has
//    no helper for the rotations (doc/field_notes.md);
//  - one setup shared by every load case: supports are fixed for the model, loads vary per
//    case; a rigid (RBE2-like) coupling makes its surface's DoFs slaves of six master DoFs
//    (translation and rotation of the reference point) appended after the DoFHandler's, as
//    AffineConstraints lines u_i = t_c + (θ × (x_i − c))_c, so that the coupling's wrench acts
//    on the masters and every load case costs one solve of the condensed system; that solve is
//    AMG-CG (ML with the rigid-body modes, masters included) or a CHOLMOD Cholesky
//    factorisation computed once and reused by back-substitution (fe/sparse_cholesky.h). The
//    former superposition of the surface's unit rigid motions (one solve per rigid mode) is
//    kept as a reference (Settings::rigid_coupling);
//  - von Mises stress evaluated at the vertices of every cell, where the linear (P2) or
//    constant (P1) stress of a simplex takes its extremes, split into the peak of the body and
//    the peak next to idealised load introductions (clamps, rigid couplings), which does not
//    converge under refinement;
//  - TimerOutput sections for setup, assembly, preconditioner, solve and output.
#pragma once

#include <seiche/fe/gmsh_mesh.h>
#include <seiche/fe/load_case.h>
#include <seiche/fe/material.h>

#include <deal.II/lac/vector.h>

#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace seiche::fe
{
  struct StressPeak
  {
    double  von_mises = 0;         ///< Pa
    Vector3 location  = {{0, 0, 0}}; ///< m
  };

  struct SurfaceWrench
  {
    Vector3 force           = {{0, 0, 0}}; ///< N, the force the surface receives from outside
    Vector3 moment          = {{0, 0, 0}}; ///< N m, about reference_point
    Vector3 reference_point = {{0, 0, 0}};
  };

  /// One solved load case.
  struct StaticSolution
  {
    std::string                          load_case;
    dealii::TrilinosWrappers::MPI::Vector displacement;
    /// Peak von Mises outside the load-introduction zones (the converging hot spots).
    StressPeak peak_body;
    /// Peak von Mises within the load-introduction zones (singular, reported apart).
    StressPeak peak_load_introduction;
    /// Peak von Mises outside the zones under the nodal-averaging convention of most codes
    /// (CalculiX, Abaqus): the stress tensor averaged at each mesh vertex over the cells that
    /// share it, then σ_vm. peak_body is the per-cell maximum, which is never below it.
    StressPeak peak_body_nodal_average;
    /// Reactions of supports and rigid couplings: the wrench each surface receives.
    std::map<std::string, SurfaceWrench> surface_wrenches;
    /// Rigid motion (u_x, u_y, u_z, θ_x, θ_y, θ_z) of each rigid coupling's reference point.
    std::map<std::string, std::array<double, 6>> coupling_motions;
    unsigned int cg_iterations = 0;
    /// Force balance ‖Σ support reactions + Σ applied forces‖ / ‖Σ applied forces‖ (remote
    /// forces and constant tractions times their surface's area; the first dim components).
    /// NaN when the case also has loads whose resultant is not summed (pressures,
    /// position-dependent tractions, gravity) or applies no net force.
    double equilibrium_error = std::numeric_limits<double>::quiet_NaN();
  };

  class SparseCholesky;

  /// How the condensed system K_c x = b of a load case is solved.
  enum class LinearSolver
  {
    amg_cg,  ///< CG preconditioned with ML aggregation AMG
    cholesky ///< CHOLMOD supernodal Cholesky, factorised once, back-substitution per solve
  };

  /// How rigid couplings enter the system.
  enum class RigidCouplingMethod
  {
    /// The surface's DoFs are slaves of six master DoFs (one solve per load case).
    master_slave,
    /// The surface is held and its unit rigid motions are superposed (one solve per rigid
    /// mode of every coupling, plus one per load case): the former method, a reference.
    unit_motions
  };

  /// Which forms of the stiffness matrix assemble_system() builds.
  enum class StiffnessForms
  {
    condensed,     ///< Cᵀ K C with the supports and couplings: what solve() needs
    unconstrained, ///< K alone (get_stiffness_matrix()), for a reduction with its own interfaces
    both
  };

  template <int dim>
  class ElasticityProblem
  {
  public:
    struct Settings
    {
      LinearSolver        solver         = LinearSolver::amg_cg;
      RigidCouplingMethod rigid_coupling = RigidCouplingMethod::master_slave;
      /// ML aggregation AMG (amg_cg): drop tolerance of the strength-of-connection graph,
      /// smoothed or plain aggregation, smoother (an ML name: Chebyshev, symmetric
      /// Gauss-Seidel, ...) and its sweeps (Chebyshev: the polynomial degree). Measured on the
      /// load cell in benchmarks/fe/README.md: threshold 0 (no weak connection dropped) cut
      /// ML's set-up by 37 % and CG from 70 to 53 iterations against 1e-2; plain aggregation
      /// (the tentative prolongator unsmoothed, Vaněk, Mandel & Brezina 1996 without their
      /// smoothing step) keeps the coarse operator 5× sparser on degree-2 tetrahedra and cuts
      /// ML's set-up 4×, for about twice the CG iterations, each half the cost with a degree-1
      /// Chebyshev smoother.
      double       aggregation_threshold = 0;
      bool         smoothed_aggregation  = false;
      std::string  smoother_type         = "Chebyshev";
      unsigned int smoother_sweeps       = 1;
      /// ML's setting for higher-order elements (degree > 1 only).
      bool higher_order_elements = true;
      unsigned int degree = 2;
      StiffnessForms stiffness_forms = StiffnessForms::condensed;
      /// 2-D only: plane stress instead of plane strain.
      bool         plane_stress = false;
      double       relative_tolerance = 1e-10;
      unsigned int max_iterations     = 5000;
      /// Points closer than this to a clamped or rigidly coupled surface belong to its
      /// load-introduction zone (m); 0 puts every point in the body.
      double load_introduction_distance = 0;
    };

    ElasticityProblem(const dealii::Triangulation<dim> &triangulation,
                      const PhysicalGroups             &groups,
                      const IsotropicElasticMaterial   &material,
                      const Settings                   &settings);
    ~ElasticityProblem();

    /// Distribute DoFs, build the constraints of the supports and of the rigid couplings, and
    /// the sparsity pattern. Throws naming the group when a surface does not exist or holds no
    /// boundary face.
    void setup_system(const std::vector<Support>     &supports,
                      const std::vector<std::string> &rigid_coupling_surfaces);

    /// Assemble the stiffness matrix in the forms of Settings::stiffness_forms. The AMG
    /// preconditioner is set up on the first iterative solve, so that users of the matrices
    /// alone (e.g. a direct factorisation in the reduction) do not pay for it.
    void assemble_system();

    /// Assemble the consistent mass matrix (plain, unconstrained), e.g. for modal analysis.
    void assemble_mass_matrix();

    /// Solve one load case (every load must name an existing surface); the solution carries
    /// its equilibrium check.
    StaticSolution solve(const LoadCase &load_case);

    /// The force balance of a solved load case (StaticSolution::equilibrium_error).
    double equilibrium_error(const LoadCase &load_case, const StaticSolution &solution) const;

    /// Solve K u = f with u prescribed at the supported DoFs (`dirichlet` holds those values,
    /// the rest of it is ignored) and, with master–slave couplings, the wrench `master_load`
    /// (F, M about the reference point per coupling, n_master_dofs() entries; empty: none) on
    /// the couplings' masters, whose solved values go to `masters` when given. Returns the
    /// CG iterations (0 for a direct solve).
    unsigned int solve_linear_system(const dealii::TrilinosWrappers::MPI::Vector &f,
                                     const dealii::TrilinosWrappers::MPI::Vector &dirichlet,
                                     dealii::TrilinosWrappers::MPI::Vector       &u,
                                     const dealii::Vector<double> &master_load = {},
                                     dealii::Vector<double>       *masters     = nullptr);

    /// The load vector of a load case without its rigid remote loads.
    dealii::TrilinosWrappers::MPI::Vector assemble_load_vector(const LoadCase &load_case);

    /// Displacement field of the unit rigid motion `mode` (0–2 translations, 3–5 rotations
    /// about `reference`; in 2-D 0, 1 translations and 2 the rotation) on every DoF.
    dealii::TrilinosWrappers::MPI::Vector rigid_motion(unsigned int mode,
                                                       const Vector3 &reference) const;

    /// The wrench that the constrained DoFs of `surface` receive for the displacement u and
    /// load f (r = K u − f summed over the surface, moments about `reference`).
    SurfaceWrench surface_wrench(const std::string                           &surface,
                                 const dealii::TrilinosWrappers::MPI::Vector &u,
                                 const dealii::TrilinosWrappers::MPI::Vector &f,
                                 const Vector3                               &reference) const;

    /// Area-weighted centroid and area of a named surface.
    Vector3 surface_centroid(const std::string &surface) const;
    double  surface_area(const std::string &surface) const;

    /// Whether `p` lies within the load-introduction distance of a clamped or rigidly coupled
    /// surface (the bounding box of the surface, widened by that distance).
    bool in_load_introduction_zone(const dealii::Point<dim> &p) const;

    /// Von Mises peaks of a displacement field (see Settings::load_introduction_distance).
    std::pair<StressPeak, StressPeak> stress_peaks(const dealii::TrilinosWrappers::MPI::Vector &u) const;

    /// Von Mises stress and the Cauchy stress tensor (Voigt order xx, yy, zz, yz, xz, xy) at a
    /// point given as a cell and a point in its reference cell.
    std::array<double, 6>
    stress_at(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
              const dealii::Point<dim>                                     &reference_point,
              const dealii::TrilinosWrappers::MPI::Vector                  &u) const;

    /// Write displacement, von Mises stress and the stress tensor (VTU).
    void output_results(const StaticSolution &solution, const std::filesystem::path &vtu) const;

    const dealii::DoFHandler<dim>          &get_dof_handler() const { return dof_handler; }
    const dealii::Mapping<dim>             &get_mapping() const { return *mapping; }
    const dealii::FiniteElement<dim>       &get_fe() const { return *fe; }
    const dealii::AffineConstraints<double> &get_constraints() const { return constraints; }
    /// K without constraints; assembled only with StiffnessForms::unconstrained or both.
    const dealii::TrilinosWrappers::SparseMatrix &get_stiffness_matrix() const;
    const dealii::TrilinosWrappers::SparseMatrix &get_mass_matrix() const { return mass_matrix; }
    const dealii::IndexSet &surface_dofs(const std::string &surface) const;
    const IsotropicElasticMaterial &get_material() const { return material; }
    const Settings                 &get_settings() const { return settings; }
    dealii::TimerOutput            &get_timer() { return timer; }
    bool                            is_simplex_mesh() const { return simplex; }
    /// Master DoFs of the rigid couplings (appended after the DoFHandler's in the condensed
    /// system): n_rigid_modes(dim) per coupling, padded in 2-D to a multiple of dim for ML's
    /// nodal blocks; 0 with unit motions.
    unsigned int n_master_dofs() const { return n_masters; }
    /// CG iterations of every solve so far, in order (unit motions of rigid couplings included).
    const std::vector<unsigned int> &get_solve_iterations() const { return solve_iterations; }

  private:
    /// Body and zone peaks per cell, and the body peak of the vertex-averaged stress when
    /// `nodal_average` is given.
    std::pair<StressPeak, StressPeak> stress_peaks(const dealii::TrilinosWrappers::MPI::Vector &u,
                                                   StressPeak *nodal_average) const;
    /// ∫_S dA and ∫_S x dA over a named surface.
    std::pair<double, dealii::Point<dim>> surface_area_and_moment(const std::string &surface) const;

    /// Σ K_e u_e over the cells that hold a marked DoF: K u on the marked DoFs' rows, and on
    /// every row when u vanishes off the marked DoFs. Reactions and prescribed displacements
    /// need no global K this way.
    dealii::TrilinosWrappers::MPI::Vector
    stiffness_product_near(const std::vector<bool>                     &marked,
                           const dealii::TrilinosWrappers::MPI::Vector &u) const;

    /// Elasticity tensor-free form of σ(ε) = λ tr(ε) I + 2 μ ε, with the plane-stress λ in 2-D.
    double effective_lambda() const;
    void   check_surface(const std::string &surface) const;
    dealii::types::boundary_id boundary_id(const std::string &surface) const;

    const dealii::Triangulation<dim> &triangulation;
    PhysicalGroups                    groups;
    IsotropicElasticMaterial          material;
    Settings                          settings;
    bool                              simplex;

    std::unique_ptr<dealii::FiniteElement<dim>> fe;
    std::unique_ptr<dealii::Mapping<dim>>       mapping;
    std::unique_ptr<dealii::Quadrature<dim>>     quadrature;
    std::unique_ptr<dealii::Quadrature<dim - 1>> face_quadrature;
    dealii::DoFHandler<dim>                     dof_handler;

    std::vector<Support>                      supports;
    std::vector<std::string>                  rigid_surfaces;
    std::map<std::string, dealii::IndexSet>   dofs_of_surface;
    std::map<std::string, Vector3>            rigid_reference_points;
    std::vector<dealii::Point<dim>>           support_points;
    std::vector<unsigned char>                dof_component; ///< vector component of each DoF
    /// Bounding boxes of the clamped and rigidly coupled surfaces, widened by the
    /// load-introduction distance.
    std::vector<std::pair<dealii::Point<dim>, dealii::Point<dim>>> load_introduction_boxes;

    /// Supports (homogeneous lines) and rigid couplings (slave lines on the masters, or
    /// homogeneous lines with unit motions), on n_dofs + n_masters indices.
    dealii::AffineConstraints<double>       constraints;
    unsigned int                            n_masters = 0;
    unsigned int                            masters_per_coupling() const;
    dealii::TrilinosWrappers::SparseMatrix  stiffness_matrix;  ///< K, no constraints
    /// Cᵀ K C on n_dofs + n_masters rows, constrained rows and columns trivial.
    dealii::TrilinosWrappers::SparseMatrix  condensed_matrix;
    std::unique_ptr<SparseCholesky>         cholesky; ///< of condensed_matrix, on first use
    /// x = K_c⁻¹ b on the condensed system; returns CG iterations (0 for Cholesky).
    unsigned int solve_condensed(const dealii::Vector<double> &b, dealii::Vector<double> &x);
    dealii::TrilinosWrappers::SparseMatrix  mass_matrix;
    dealii::TrilinosWrappers::PreconditionAMG preconditioner;
    bool                                    preconditioner_ready = false;
    void                                    setup_preconditioner();
    std::vector<double>                     null_space; ///< rigid-body modes, column-major

    /// Unit rigid motions of every rigid coupling: solution fields and the wrenches they
    /// cause on every rigid surface, computed on first use and shared by all load cases.
    struct UnitMotions
    {
      std::vector<dealii::TrilinosWrappers::MPI::Vector> fields;
      dealii::FullMatrix<double>                         wrench_matrix;
      bool                                               ready = false;
    };
    UnitMotions               unit_motions;
    std::vector<unsigned int> solve_iterations;
    void        compute_unit_motions();

    mutable dealii::TimerOutput timer;
  };

  /// Number of rigid-body modes in `dim` dimensions (3 or 6).
  constexpr unsigned int n_rigid_modes(int dim) { return dim == 2 ? 3 : 6; }
} // namespace seiche::fe

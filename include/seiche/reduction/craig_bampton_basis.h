// Craig–Bampton reduction of a linear-elastic body with two interfaces (Craig & Bampton 1968;
// validation.md §5), in the style of the deal.II tutorials: setup_system(), assemble(), then one
// function per ingredient of the basis, and run() doing them in order.
//
// Each interface is a physical surface tied to one 6-DOF node at its centroid. With the rigid
// (RBE2-like) coupling the surface moves as a rigid body with its node, so the 12 boundary DOFs
// are those of the two nodes and every other FE DOF is interior. The basis is
//
//     u = T q,   T = [Ψ Φ],   q = (bottom u, θ; top u, θ; η_1 … η_k)
//
// Ψ (static constraint modes, Guyan): the field for a unit motion of one interface DOF with the
// other eleven held, Ψ_i = −K_ii⁻¹ K_ib R_b (R_b the unit rigid motion of the surface);
// Φ: the first k fixed-interface normal modes of (K_ii, M_ii), mass-normalised. Then
// K̂ = Tᵀ K T = diag(K_bb + K_bi Ψ, Ω²) and M̂ = Tᵀ M T. The static response to interface loads
// is exact for any k; natural frequencies under other boundary conditions converge from above.
//
// Stress modes σ_j = σ(T e_j) are linear in q, so the stress at any instant is Σ q_j σ_j and
// von Mises is taken of that sum, never summed itself. They are kept at the mesh vertices
// (averaged over the cells that share one, for the full-field VTU) and, exactly, at the hot
// spots: the highest-stressed cell vertices under each of the 12 unit interface loads (unit
// force or moment on one interface, the other held), outside the load-introduction zones of
// the couplings, whose stress is singular.
//
// Only the rigid coupling is implemented; the averaging (RBE3-like) coupling, which leaves the
// surface free and needs the interface node tied through weighted-average constraints, is not.
#pragma once

#include <seiche/fe/elasticity_problem.h>
#include <seiche/io/superelement_data.h>
#include <seiche/reduction/shift_invert_eigensolver.h>

#include <Eigen/Dense>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace seiche::reduction
{
  struct CraigBamptonParameters
  {
    std::string  bottom_interface = "bottom_load";
    std::string  top_interface    = "top_load";
    fe::Coupling coupling         = fe::Coupling::rigid;
    /// k, the number of fixed-interface normal modes.
    unsigned int n_modes = 20;
    /// Shift of the shift-invert eigensolves, σ = −(2π f_shift)²: slightly negative, so that
    /// free–free problems stay positive definite (notes.md).
    double shift_frequency_Hz = 10;
    /// Hot spots kept per unit interface load (12 loads; duplicates are merged).
    unsigned int hotspots_per_load = 2;
    /// Flexible frequencies of the full-model references (0: references not computed).
    unsigned int n_reference_frequencies = 10;

    /// Throws std::invalid_argument naming the offending parameter.
    void check() const;
  };

  /// A candidate hot spot: a vertex of a cell, and its exact stress modes (6 × (12 + k)).
  struct StressHotSpot
  {
    Eigen::Vector3d position;
    unsigned int    vertex = 0; ///< global vertex index
    Eigen::MatrixXd stress_modes;
  };

  /// The first flexible natural frequencies (Hz) of the full FE model and of the superelement
  /// under the same boundary conditions other than the basis's (validation.md §5).
  struct ReferenceFrequencies
  {
    std::vector<double> full_fixed_free, reduced_fixed_free; ///< bottom held, top free
    std::vector<double> full_free, reduced_free;             ///< nothing held, rigid modes dropped
  };

  class CraigBamptonBasis
  {
  public:
    CraigBamptonBasis(const dealii::Triangulation<3>         &triangulation,
                      const fe::PhysicalGroups               &groups,
                      const fe::IsotropicElasticMaterial     &material,
                      const fe::ElasticityProblem<3>::Settings &fe_settings,
                      const CraigBamptonParameters           &parameters);

    /// DoFs, the rigid couplings of both interfaces, interior/boundary split. Throws when an
    /// interface surface is missing or k is not below the number of interior DOFs.
    void setup_system();
    /// K and M of the full model (plain, no constraints), copied into Eigen for the reduction.
    void assemble();
    void compute_constraint_modes();
    void compute_normal_modes();
    /// K̂, M̂, the floating-frame invariants and the orthonormalised variant.
    void compute_reduced_matrices();
    void compute_stress_modes();
    /// Full-model and reduced natural frequencies, fixed–free and free–free.
    void compute_reference_frequencies();
    /// All of the above in order.
    void run();

    /// The superelement as plain data (what the HDF5 file holds; the input hash and the
    /// parameters are the caller's, see load_or_build_superelement()).
    io::SuperelementData superelement() const;

    /// u = T q on every FE DOF.
    dealii::TrilinosWrappers::MPI::Vector expand(const Eigen::VectorXd &q) const;
    /// Interface node positions, bottom then top.
    const std::array<Eigen::Vector3d, 2> &interface_positions() const { return nodes; }
    const Eigen::MatrixXd &transformation() const { return basis; }
    const Eigen::MatrixXd &reduced_stiffness() const { return K_hat; }
    const Eigen::MatrixXd &reduced_mass() const { return M_hat; }
    const Eigen::VectorXd &modal_frequencies_Hz() const { return frequencies_Hz; }
    const std::vector<StressHotSpot> &hot_spots() const { return hotspots; }
    const ReferenceFrequencies       &reference_frequencies() const { return references; }
    unsigned int n_interior_dofs() const { return static_cast<unsigned int>(interior.size()); }
    unsigned int n_basis_vectors() const { return 12 + parameters.n_modes; }
    /// Reduced coordinates of the static response to a unit wrench (F, M about the node) on
    /// interface `s` (0 bottom, 1 top) with the other interface held.
    Eigen::VectorXd unit_load_coordinates(unsigned int s, unsigned int component) const;
    fe::ElasticityProblem<3>       &fe_problem() { return *elasticity; }
    const std::map<std::string, double> &phase_wall_times() const { return wall_times; }

  private:
    /// Pᵀ A P for the model whose surfaces in `masters` move rigidly with their nodes and
    /// whose other interface surfaces are held: P maps (interior DOFs, 6 per master) to all
    /// DOFs. With no masters this is the interior block A_ii.
    SparseMatrix project(const SparseMatrix &A, const std::vector<unsigned int> &masters) const;
    /// Unit rigid motion `mode` of interface `s` about its node, on every DOF.
    Eigen::VectorXd rigid_field(unsigned int s, unsigned int mode) const;

    const dealii::Triangulation<3>  &triangulation;
    fe::PhysicalGroups               groups;
    fe::IsotropicElasticMaterial     material;
    fe::ElasticityProblem<3>::Settings fe_settings;
    CraigBamptonParameters           parameters;
    double                           shift;

    std::unique_ptr<fe::ElasticityProblem<3>> elasticity;
    std::array<std::string, 2>                surfaces;
    std::array<Eigen::Vector3d, 2>            nodes;
    /// interior[j]: FE DOF of interior index j; interface_of[d]: −1 interior, else 0/1.
    std::vector<unsigned int> interior;
    std::vector<int>          interface_of;
    std::vector<Eigen::Vector3d> support_points;
    std::vector<unsigned int>    component;

    SparseMatrix K, M;   ///< full model, all DOFs
    SparseMatrix K_ii, M_ii;
    std::unique_ptr<ShiftInvertEigensolver> interior_solver;

    Eigen::MatrixXd basis;          ///< T, n_dofs × (12 + k)
    Eigen::VectorXd frequencies_Hz; ///< fixed-interface modes
    Eigen::MatrixXd K_hat, M_hat;

    Eigen::Matrix<double, 6, 6> rigid_mass_matrix;
    Eigen::MatrixXd             rigid_flexible_coupling;
    double                      total_mass = 0;
    Eigen::Vector3d             center_of_mass;
    Eigen::Matrix3d             inertia_about_center_of_mass;
    Eigen::MatrixXd             orthonormal_basis;
    Eigen::VectorXd             orthonormal_frequencies_Hz;

    std::vector<StressHotSpot>  hotspots;
    Eigen::MatrixXd             vertex_points;
    Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cells;
    Eigen::MatrixXd             vertex_displacement_modes, vertex_stress_modes;

    ReferenceFrequencies          references;
    std::map<std::string, double> wall_times;
  };
} // namespace seiche::reduction

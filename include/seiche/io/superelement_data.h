// The Craig–Bampton superelement of a load cell, as plain Eigen structures: what the
// `reduction` module writes to HDF5 and what `mbd` reads back without deal.II.
//
// Coordinates q (size 12 + k), in the cell's own (mesh) frame, SI units:
//   q[0..5]   bottom interface node: u_x, u_y, u_z, θ_x, θ_y, θ_z
//   q[6..11]  top interface node, same order
//   q[12..]   amplitudes of the k fixed-interface normal modes (mass-normalised)
// so that the full displacement field is u = T q, T = [Ψ Φ] (validation.md §5).
#pragma once

#include <Eigen/Dense>

#include <string>

namespace seiche::io
{
  struct SuperelementData
  {
    Eigen::MatrixXd mass;      ///< M̂ = Tᵀ M T, (12 + k) × (12 + k)
    Eigen::MatrixXd stiffness; ///< K̂ = Tᵀ K T, (12 + k) × (12 + k)

    /// Interface node positions in the cell frame, row 0 bottom, row 1 top (m).
    Eigen::Matrix<double, 2, 3> interface_positions;

    Eigen::VectorXd modal_frequencies_Hz; ///< the k fixed-interface modes

    /// Candidate hot spots (rows: points in the cell frame, m) and their stress modes: the
    /// Cauchy stress at hot spot h for unit q_j is the Voigt vector
    /// (σ_xx, σ_yy, σ_zz, σ_yz, σ_xz, σ_xy) = hotspot_stress_modes.block(6 h, j, 6, 1), in Pa.
    /// von Mises is computed from the summed tensor, never summed itself.
    Eigen::MatrixXd hotspot_positions;
    Eigen::MatrixXd hotspot_stress_modes;

    /// Rigid-body inertia of the cell from the FE mass matrix (kg, m, kg m²), the centre of
    /// mass and inertia tensor (about the centre of mass) in the cell frame.
    double          total_mass = 0;
    Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_about_center_of_mass = Eigen::Matrix3d::Zero();

    std::string coupling;    ///< "rigid" or "averaging"
    std::string input_hash;  ///< hash of the inputs (mesh, material, k, coupling)

    unsigned n_modes() const { return static_cast<unsigned>(mass.rows()) - 12; }
  };
} // namespace seiche::io

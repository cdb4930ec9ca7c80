// A recovery-based error indicator of the stress (Zienkiewicz and Zhu, "A simple error
// estimator and adaptive procedure for practical engineering analysis", Int. J. Numer. Meth.
// Engng 24 (1987) 337–357): the FE stress σ_h is discontinuous between cells; the recovered
// stress σ* is its average at each mesh vertex over the cells sharing it (the nodal-averaged
// field of StaticSolution::peak_body_nodal_average), and σ* − σ_h measures the local error.
//
// Seiche judges a peak von Mises stress, a pointwise quantity, so the indicator of a cell is
// pointwise too and aimed at the peak: at each of the cell's vertices x_v (where the
// polynomial stress of a simplex takes its extremes) the von Mises equivalent of
// σ*(x_v) − σ_h|_K(x_v), relative to a reference stress σ_ref (the peak), is weighted by the
// local stress level min(1, σ_vm(σ_h|_K(x_v)) / σ_ref): an error where the stress is far below
// the peak cannot move the peak, so it is allowed to be larger there (in proportion). The
// cell's value is the largest over its vertices. It scales as h^p for degree p, like the
// stress error itself, which is what fe/mesh_size_field.h turns into a target element size.
// Vertices inside a load-introduction zone (ElasticityProblem::in_load_introduction_zone, the
// zones the scene leaves out of its verdict) are skipped: the idealised constraint's singular
// stress there would draw every refinement to it.
#pragma once

#include <seiche/fe/elasticity_problem.h>

#include <vector>

namespace seiche::fe
{
  struct StressErrorIndicator
  {
    /// Per active cell (in the order of active_cell_iterators()): max over the cell's
    /// vertices outside the load-introduction zones of
    /// min(1, σ_vm(σ_h) / σ_ref) · σ_vm(σ* − σ_h) / σ_ref.
    std::vector<double> values;
    /// Per active cell: every vertex lies in a load-introduction zone (value 0).
    std::vector<bool> excluded;
  };

  /// The indicator of displacement field `u` of `problem`, relative to `reference_stress`
  /// (Pa, > 0).
  template <int dim>
  StressErrorIndicator stress_error_indicator(const ElasticityProblem<dim>                &problem,
                                              const dealii::TrilinosWrappers::MPI::Vector &u,
                                              double reference_stress);

  /// The cell-wise maximum of two indicators of the same mesh (several load cases), into `a`.
  void combine_maximum(StressErrorIndicator &a, const StressErrorIndicator &b);
} // namespace seiche::fe

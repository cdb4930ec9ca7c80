// The target element size of the next mesh of a stress-focused convergence series, from the
// stress error indicator of the current solution (fe/stress_error_indicator.h).
//
// The stress error of degree-p elements falls as h^p (Ciarlet, The Finite Element Method for
// Elliptic Problems, ch. 3), so a cell whose indicator is η reaches the target η_t at
//
//   h_new = h_old (η_t / η)^(1/p),
//
// the size update of Zienkiewicz and Zhu (1987, §5). Each step's change is bounded (at most
// `max_refinement` finer and `max_coarsening` coarser, so that one noisy indicator value
// cannot empty or flood the mesh), and clipped to [min_size, max_size]; cells of the
// load-introduction zones (excluded from the indicator) keep their size. Sizes go to the mesh
// vertices as the smallest target of the cells sharing each vertex, then are graded, h_a ≤
// h_b + g |x_a − x_b| along every edge, so that the mesher sees no jump it cannot follow. The
// result is a piecewise-linear field on the current mesh, which gmsh takes as its background
// mesh (fe/gmsh_mesh.h).
#pragma once

#include <seiche/fe/stress_error_indicator.h>

#include <deal.II/grid/tria.h>

#include <array>
#include <limits>
#include <vector>

namespace seiche::fe
{
  /// A size field on a simplex mesh: piecewise linear, given at the vertices.
  struct MeshSizeField
  {
    unsigned int                          dim = 3;
    std::vector<std::array<double, 3>>    vertices;  ///< m (z = 0 in 2-D)
    std::vector<std::array<unsigned, 4>>  simplices; ///< dim + 1 vertex indices used
    std::vector<double>                   sizes;     ///< m, per vertex

    double min_size() const;
    double max_size() const;
  };

  struct SizeFieldSettings
  {
    unsigned int degree = 2;   ///< p of the elements
    double       target = 0;   ///< η_t, in the indicator's units (> 0)
    double       min_size = 0; ///< m
    double       max_size = std::numeric_limits<double>::infinity(); ///< m
    double       max_refinement = 4; ///< h_new ≥ h_old / max_refinement
    double       max_coarsening = 2; ///< h_new ≤ h_old · max_coarsening
    double       grading = 0.4;      ///< g: the size may grow by g per unit distance
  };

  /// Mean edge length of every active cell (in the order of active_cell_iterators()).
  template <int dim>
  std::vector<double> cell_sizes(const dealii::Triangulation<dim> &triangulation);

  /// The next mesh's size field. Throws unless the mesh is made of simplices and the indicator
  /// has one value per active cell.
  template <int dim>
  MeshSizeField stress_focused_size_field(const dealii::Triangulation<dim> &triangulation,
                                          const StressErrorIndicator       &indicator,
                                          const SizeFieldSettings          &settings);
} // namespace seiche::fe

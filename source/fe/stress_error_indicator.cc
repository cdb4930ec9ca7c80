#include <seiche/fe/stress_error_indicator.h>
#include <seiche/fe/von_mises.h>

#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <stdexcept>

namespace seiche::fe
{
  template <int dim>
  StressErrorIndicator stress_error_indicator(const ElasticityProblem<dim>                &problem,
                                              const dealii::TrilinosWrappers::MPI::Vector &u,
                                              const double reference_stress)
  {
    if (!(reference_stress > 0))
      throw std::invalid_argument("stress_error_indicator: the reference stress must be positive");
    const auto &dof_handler   = problem.get_dof_handler();
    const auto &triangulation = dof_handler.get_triangulation();
    const auto &material      = problem.get_material();
    const bool  plane_stress  = problem.get_settings().plane_stress;

    // The cell's vertices as quadrature points, in the cell's vertex order.
    const dealii::ReferenceCell reference = triangulation.begin_active()->reference_cell();
    std::vector<dealii::Point<dim>> points;
    for (const unsigned v : reference.vertex_indices())
      points.push_back(reference.template vertex<dim>(v));
    const dealii::Quadrature<dim> q(points, std::vector<double>(points.size(), 1.0));
    dealii::FEValues<dim>         fv(problem.get_mapping(), problem.get_fe(), q,
                                     dealii::update_gradients | dealii::update_quadrature_points);
    const dealii::FEValuesExtractors::Vector     displacement(0);
    std::vector<dealii::SymmetricTensor<2, dim>> strain(q.size());

    // First pass: σ_h at every cell's vertices, summed per mesh vertex (σ*).
    const unsigned                     n_cells = triangulation.n_active_cells();
    std::vector<std::array<double, 6>> cell_stress(n_cells * q.size());
    std::vector<std::array<double, 6>> recovered(triangulation.n_vertices(), std::array<double, 6>{});
    std::vector<unsigned>              n_sharing(triangulation.n_vertices(), 0);
    std::vector<bool>                  in_zone(triangulation.n_vertices(), false);
    unsigned                           index = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        fv.reinit(cell);
        fv[displacement].get_function_symmetric_gradients(u, strain);
        for (unsigned k = 0; k < q.size(); ++k, ++index)
          {
            cell_stress[index] = cauchy_stress<dim>(strain[k], material.lambda(), material.mu(), plane_stress);
            const unsigned v   = cell->vertex_index(k);
            for (unsigned c = 0; c < 6; ++c)
              recovered[v][c] += cell_stress[index][c];
            ++n_sharing[v];
            in_zone[v] = problem.in_load_introduction_zone(fv.quadrature_point(k));
          }
      }
    for (unsigned v = 0; v < recovered.size(); ++v)
      if (n_sharing[v] > 0)
        for (double &c : recovered[v])
          c /= n_sharing[v];

    // Second pass: the largest von Mises equivalent of σ* − σ_h at the cell's vertices.
    StressErrorIndicator result;
    result.values.assign(n_cells, 0.0);
    result.excluded.assign(n_cells, true);
    index = 0;
    unsigned c_index = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        for (unsigned k = 0; k < q.size(); ++k, ++index)
          {
            const unsigned v = cell->vertex_index(k);
            if (in_zone[v])
              continue;
            std::array<double, 6> difference;
            for (unsigned c = 0; c < 6; ++c)
              difference[c] = recovered[v][c] - cell_stress[index][c];
            const double relevance = std::min(1.0, von_mises(cell_stress[index]) / reference_stress);
            result.values[c_index] = std::max(result.values[c_index],
                                              relevance * von_mises(difference) / reference_stress);
            result.excluded[c_index] = false;
          }
        ++c_index;
      }
    return result;
  }

  void combine_maximum(StressErrorIndicator &a, const StressErrorIndicator &b)
  {
    if (a.values.empty())
      {
        a = b;
        return;
      }
    if (a.values.size() != b.values.size())
      throw std::invalid_argument("combine_maximum: indicators of different meshes");
    for (unsigned i = 0; i < a.values.size(); ++i)
      {
        a.values[i]   = std::max(a.values[i], b.values[i]);
        a.excluded[i] = a.excluded[i] && b.excluded[i];
      }
  }

  template StressErrorIndicator stress_error_indicator<2>(const ElasticityProblem<2> &,
                                                          const dealii::TrilinosWrappers::MPI::Vector &,
                                                          double);
  template StressErrorIndicator stress_error_indicator<3>(const ElasticityProblem<3> &,
                                                          const dealii::TrilinosWrappers::MPI::Vector &,
                                                          double);
} // namespace seiche::fe

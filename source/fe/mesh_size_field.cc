#include <seiche/fe/mesh_size_field.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace seiche::fe
{
  double MeshSizeField::min_size() const
  {
    return sizes.empty() ? 0.0 : *std::min_element(sizes.begin(), sizes.end());
  }

  double MeshSizeField::max_size() const
  {
    return sizes.empty() ? 0.0 : *std::max_element(sizes.begin(), sizes.end());
  }

  template <int dim>
  std::vector<double> cell_sizes(const dealii::Triangulation<dim> &triangulation)
  {
    std::vector<double> h;
    h.reserve(triangulation.n_active_cells());
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        double sum = 0;
        for (const unsigned l : cell->line_indices())
          sum += cell->line(l)->diameter();
        h.push_back(sum / cell->n_lines());
      }
    return h;
  }

  template <int dim>
  MeshSizeField stress_focused_size_field(const dealii::Triangulation<dim> &triangulation,
                                          const StressErrorIndicator       &indicator,
                                          const SizeFieldSettings          &settings)
  {
    const unsigned n_cells = triangulation.n_active_cells();
    if (indicator.values.size() != n_cells || indicator.excluded.size() != n_cells)
      throw std::invalid_argument("stress_focused_size_field: the indicator has " +
                                  std::to_string(indicator.values.size()) + " values for " +
                                  std::to_string(n_cells) + " cells");
    if (!(settings.target > 0) || settings.degree == 0 || !(settings.min_size <= settings.max_size))
      throw std::invalid_argument("stress_focused_size_field: needs a positive target, a degree "
                                  "and min_size <= max_size");

    const std::vector<double> h_old = cell_sizes(triangulation);
    MeshSizeField             field;
    field.dim = dim;
    field.vertices.resize(triangulation.n_vertices());
    for (unsigned v = 0; v < triangulation.n_vertices(); ++v)
      for (unsigned d = 0; d < dim; ++d)
        field.vertices[v][d] = triangulation.get_vertices()[v][d];
    field.sizes.assign(triangulation.n_vertices(), std::numeric_limits<double>::infinity());

    unsigned c = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (!cell->reference_cell().is_simplex())
          throw std::invalid_argument("stress_focused_size_field: the mesh has a cell that is "
                                      "not a simplex (gmsh remeshes .geo files with simplices)");
        double h = h_old[c];
        if (!indicator.excluded[c])
          {
            const double eta   = indicator.values[c];
            const double ratio = eta > 0 ? std::pow(settings.target / eta, 1.0 / settings.degree)
                                         : settings.max_coarsening;
            h *= std::clamp(ratio, 1.0 / settings.max_refinement, settings.max_coarsening);
          }
        h = std::clamp(h, settings.min_size, settings.max_size);
        std::array<unsigned, 4> simplex{{0, 0, 0, 0}};
        for (const unsigned v : cell->vertex_indices())
          {
            simplex[v]                         = cell->vertex_index(v);
            field.sizes[cell->vertex_index(v)] = std::min(field.sizes[cell->vertex_index(v)], h);
          }
        field.simplices.push_back(simplex);
        ++c;
      }

    // Grading along the edges: relax h_a ≤ h_b + g |x_a − x_b| until nothing changes (a
    // shortest-path bound, reached in as many sweeps as the longest chain it travels).
    std::vector<std::pair<unsigned, unsigned>> edges;
    for (const auto &s : field.simplices)
      for (unsigned i = 0; i <= dim; ++i)
        for (unsigned j = i + 1; j <= dim; ++j)
          edges.emplace_back(std::min(s[i], s[j]), std::max(s[i], s[j]));
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<double> length(edges.size());
    for (unsigned e = 0; e < edges.size(); ++e)
      {
        double d2 = 0;
        for (unsigned d = 0; d < 3; ++d)
          d2 += std::pow(field.vertices[edges[e].first][d] - field.vertices[edges[e].second][d], 2);
        length[e] = std::sqrt(d2);
      }
    for (unsigned sweep = 0; sweep < 1000; ++sweep)
      {
        bool changed = false;
        for (unsigned e = 0; e < edges.size(); ++e)
          {
            double &a = field.sizes[edges[e].first], &b = field.sizes[edges[e].second];
            const double step = settings.grading * length[e];
            if (a > b + step * (1 + 1e-12))
              a = b + step, changed = true;
            else if (b > a + step * (1 + 1e-12))
              b = a + step, changed = true;
          }
        if (!changed)
          break;
      }
    // Vertices of no cell (none in a gmsh mesh) get the largest size.
    for (double &s : field.sizes)
      if (!std::isfinite(s))
        s = std::isfinite(settings.max_size) ? settings.max_size : *std::max_element(h_old.begin(), h_old.end());
    return field;
  }

  template std::vector<double> cell_sizes<2>(const dealii::Triangulation<2> &);
  template std::vector<double> cell_sizes<3>(const dealii::Triangulation<3> &);
  template MeshSizeField stress_focused_size_field<2>(const dealii::Triangulation<2> &,
                                                      const StressErrorIndicator &,
                                                      const SizeFieldSettings &);
  template MeshSizeField stress_focused_size_field<3>(const dealii::Triangulation<3> &,
                                                      const StressErrorIndicator &,
                                                      const SizeFieldSettings &);
} // namespace seiche::fe

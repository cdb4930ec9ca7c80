#include <seiche/sph/cell_linked_list.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace seiche::sph
{
  template <int dim>
  void CellLinkedList<dim>::reinit(const std::array<double, dim> &lower_corner,
                                   const std::array<double, dim> &upper_corner,
                                   const double support_radius,
                                   const unsigned int cells_per_support)
  {
    if (!(support_radius > 0) || cells_per_support == 0)
      throw std::invalid_argument("CellLinkedList: support radius and cells per support must be positive");
    lower             = lower_corner;
    reach             = cells_per_support;
    const double size = support_radius / cells_per_support;
    inverse_cell_size = 1. / size;
    std::size_t total = 1;
    for (int d = 0; d < dim; ++d)
      {
        const double extent = upper_corner[d] - lower_corner[d];
        if (!(extent > 0))
          throw std::invalid_argument("CellLinkedList: empty domain box along axis " +
                                      std::to_string(d));
        n_cells[d] = std::uint32_t(std::ceil(extent * inverse_cell_size)) + 1;
        total *= n_cells[d];
      }
    if (total > (std::size_t(1) << 31))
      throw std::invalid_argument("CellLinkedList: domain box of " + std::to_string(total) +
                                  " cells is too large for the smoothing length");
    cell_start.assign(total + 1, 0);
  }

  template <int dim>
  std::uint32_t CellLinkedList<dim>::cell_containing(const double *x) const
  {
    std::uint32_t cell = 0, stride = 1;
    for (int d = 0; d < dim; ++d)
      {
        long c = long(std::floor((x[d] - lower[d]) * inverse_cell_size));
        c      = c < 0 ? 0 : (c >= long(n_cells[d]) ? long(n_cells[d]) - 1 : c);
        cell += std::uint32_t(c) * stride;
        stride *= n_cells[d];
      }
    return cell;
  }

  template <int dim>
  std::size_t CellLinkedList<dim>::build(const std::array<const double *, dim> &coords,
                                         const std::size_t n)
  {
    const std::size_t n_cells_total = cell_start.size() - 1;
    unsorted_cell.resize(n);
    std::size_t outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside) if (n >= 4000)
    for (std::size_t i = 0; i < n; ++i)
      {
        std::uint32_t cell = 0, stride = 1;
        bool          in   = true;
        for (int d = 0; d < dim; ++d)
          {
            const double c = std::floor((coords[d][i] - lower[d]) * inverse_cell_size);
            in             = in && c >= 0 && c < double(n_cells[d]);
            cell += (in ? std::uint32_t(c) : 0) * stride;
            stride *= n_cells[d];
          }
        outside += !in;
        unsorted_cell[i] = in ? cell : std::uint32_t(n_cells_total);
      }
    if (outside > 0)
      return outside;

    // Counting sort: histogram, exclusive prefix sum, scatter (stable).
    std::fill(cell_start.begin(), cell_start.end(), 0);
    for (std::size_t i = 0; i < n; ++i)
      ++cell_start[unsorted_cell[i] + 1];
    for (std::size_t c = 0; c < n_cells_total; ++c)
      cell_start[c + 1] += cell_start[c];
    permutation.resize(n);
    particle_cell.resize(n);
    std::vector<std::uint32_t> next(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint32_t slot = next[unsorted_cell[i]]++;
        permutation[slot]        = std::uint32_t(i);
        particle_cell[slot]      = unsorted_cell[i];
      }
    return 0;
  }

  template class CellLinkedList<2>;
  template class CellLinkedList<3>;
} // namespace seiche::sph

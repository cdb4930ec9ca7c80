#include <seiche/sph/cell_linked_list.h>

#include <omp.h>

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
  void CellLinkedList<dim>::prepare(const std::size_t n, const unsigned int max_threads)
  {
    unsorted_cell.resize(n);
    permutation.resize(n);
    particle_cell.resize(n);
    const std::size_t size = std::size_t(std::max(max_threads, 1u)) * n_total_cells();
    if (counts.size() != size)
      {
        counts.assign(size, 0);
        offsets.assign(size, 0);
      }
    range_total.resize(std::max(max_threads, 1u));
    range_occupied.resize(std::max(max_threads, 1u));
    occupied.resize(n);
  }

  template <int dim>
  void CellLinkedList<dim>::reset_counts()
  {
    std::fill(counts.begin(), counts.end(), 0);
  }

  template <int dim>
  void CellLinkedList<dim>::prefix_sums(const unsigned int thread, const unsigned int n_threads)
  {
    // Each thread sums a range of cells over all threads' counts, then, once the ranges'
    // totals are known, turns its range into slots (cell-major, thread-minor: a cell's
    // particles stay in index order), lists its occupied cells and clears its counts for the
    // next sort.
    const std::size_t n_c = n_total_cells();
    const std::size_t c0 = n_c * thread / n_threads, c1 = n_c * (thread + 1) / n_threads;
    std::size_t       total = 0, n_occ = 0;
    for (std::size_t c = c0; c < c1; ++c)
      {
        std::uint32_t in_cell = 0;
        for (unsigned int p = 0; p < n_threads; ++p)
          in_cell += counts[p * n_c + c];
        total += in_cell;
        n_occ += in_cell > 0;
      }
    range_total[thread]    = total;
    range_occupied[thread] = n_occ;
#pragma omp barrier
    std::size_t base = 0, k = 0;
    for (unsigned int p = 0; p < thread; ++p)
      {
        base += range_total[p];
        k += range_occupied[p];
      }
    for (std::size_t c = c0; c < c1; ++c)
      {
        cell_start[c]               = std::uint32_t(base);
        const std::size_t cell_base = base;
        for (unsigned int p = 0; p < n_threads; ++p)
          {
            std::uint32_t &count = counts[p * n_c + c];
            offsets[p * n_c + c] = std::uint32_t(base);
            base += count;
            count = 0;
          }
        if (base > cell_base)
          occupied[k++] = std::uint32_t(c);
      }
    if (thread + 1 == n_threads)
      {
        cell_start[n_c] = std::uint32_t(base);
        n_occupied      = k;
      }
#pragma omp barrier
  }

  template <int dim>
  std::size_t CellLinkedList<dim>::build(const std::array<const double *, dim> &coords,
                                         const std::size_t n)
  {
    const unsigned int max_threads = n >= 4000 ? unsigned(omp_get_max_threads()) : 1u;
    prepare(n, max_threads);
    std::size_t outside = 0;
#pragma omp parallel num_threads(max_threads)
    {
      const unsigned int thread    = unsigned(omp_get_thread_num());
      const unsigned int n_threads = unsigned(omp_get_num_threads());
      const auto [first, last]     = thread_range(n, 1, thread, n_threads);
      std::size_t mine             = 0;
      for (std::size_t i = first; i < last; ++i)
        {
          std::array<double, dim> x;
          for (int d = 0; d < dim; ++d)
            x[d] = coords[d][i];
          mine += !bin(thread, i, x);
        }
#pragma omp atomic
      outside += mine;
#pragma omp barrier
      if (outside == 0)
        {
          prefix_sums(thread, n_threads);
          for (std::size_t i = first; i < last; ++i)
            place(thread, i);
        }
    }
    if (outside > 0)
      reset_counts();
    return outside;
  }

  template class CellLinkedList<2>;
  template class CellLinkedList<3>;
} // namespace seiche::sph

// Cell-linked list for the neighbour search: a uniform grid of cells of size 2h/k over a fixed
// domain box, rebuilt every step by a counting sort that also gives the permutation putting
// the particles in cell order (x fastest), so that the cells of one row of a (2k+1)^dim block
// are one contiguous index range. No neighbour lists are stored.
//
// The sort runs in parallel (bin, prefix_sums, place, each called by every thread of a parallel
// region) and gives the same order as a serial stable counting sort on any number of threads:
// thread t bins and places the t-th of T contiguous particle ranges, in increasing order, and
// the cells' slots go to the threads' particles in thread order.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace seiche::sph
{
  template <int dim>
  class CellLinkedList
  {
  public:
    /// A grid over the box [lower, upper] with cells of `support_radius / cells_per_support`.
    void reinit(const std::array<double, dim> &lower, const std::array<double, dim> &upper,
                double support_radius, unsigned int cells_per_support);

    /// Sort the particles whose coordinates are coords[d][i] into cells. Returns the number of
    /// particles outside the domain box (none of them is sorted then).
    std::size_t build(const std::array<const double *, dim> &coords, std::size_t n);

    /// Sizes the sort's arrays for n particles and up to max_threads threads. Not in parallel.
    void prepare(std::size_t n, unsigned int max_threads);

    /// Records the cell of particle i at x, binned by `thread`; false (and nothing binned) if
    /// x is outside the grid. Thread t must bin the t-th range, in increasing order.
    bool bin(unsigned int thread, std::size_t i, const std::array<double, dim> &x)
    {
      std::uint32_t cell = 0, stride = 1;
      bool          in   = true;
      for (int d = 0; d < dim; ++d)
        {
          const double c = std::floor((x[d] - lower[d]) * inverse_cell_size);
          in             = in && c >= 0 && c < double(n_cells[d]);
          cell += (in ? std::uint32_t(c) : 0) * stride;
          stride *= n_cells[d];
        }
      unsorted_cell[i] = cell;
      if (in)
        ++counts[std::size_t(thread) * n_total_cells() + cell];
      return in;
    }

    /// The cells' index ranges, the list of occupied cells and each thread's first slot per
    /// cell, once every particle is binned. Called by all n_threads threads of the region
    /// (two barriers inside).
    void prefix_sums(unsigned int thread, unsigned int n_threads);

    /// The sorted index of particle i (binned by `thread`; each particle placed once).
    std::uint32_t place(const unsigned int thread, const std::size_t i)
    {
      const std::uint32_t cell = unsorted_cell[i];
      const std::uint32_t slot = offsets[std::size_t(thread) * n_total_cells() + cell]++;
      permutation[slot]        = std::uint32_t(i);
      particle_cell[slot]      = cell;
      return slot;
    }

    /// Clears the counts of a sort abandoned after bin() (before prefix_sums). Not in parallel.
    void reset_counts();

    /// The particle range [first, last) thread t of n_threads bins and places, in whole
    /// chunks of `chunk` particles.
    static std::pair<std::size_t, std::size_t>
    thread_range(std::size_t n, std::size_t chunk, unsigned int thread, unsigned int n_threads)
    {
      const std::size_t n_chunks = (n + chunk - 1) / chunk;
      const std::size_t first    = n_chunks * thread / n_threads * chunk;
      const std::size_t last     = n_chunks * (thread + 1) / n_threads * chunk;
      return {std::min(first, n), std::min(last, n)};
    }

    /// order()[new_index] = old index of the particle, valid after build().
    const std::vector<std::uint32_t> &order() const { return permutation; }

    /// Cell of the particle at (sorted) index i.
    std::uint32_t cell_of(std::size_t i) const { return particle_cell[i]; }

    /// Cell containing point x (clamped to the grid).
    std::uint32_t cell_containing(const double *x) const;

    /// Call f(begin, end) for each contiguous index range of the block of cells around `cell`
    /// that can hold particles within one support radius.
    template <class F>
    void for_each_neighbour_range(const std::uint32_t cell, F &&f) const
    {
      std::array<int, dim> lo, hi;
      std::uint32_t        rest = cell;
      for (int d = 0; d < dim; ++d)
        {
          const int c = int(rest % n_cells[d]), k = int(reach), last = int(n_cells[d]) - 1;
          rest /= n_cells[d];
          lo[d] = c - k > 0 ? c - k : 0;
          hi[d] = c + k < last ? c + k : last;
        }
      for_each_block_range(lo, hi, f);
    }

    /// Call f(begin, end) for each contiguous index range of the cells that overlap the box
    /// [x − radius, x + radius] (clamped to the grid): for a search radius well below the
    /// cell size, about (1 + 2 radius / cell size)^dim cells instead of the 3^dim block.
    template <class F>
    void for_each_range_near(const double *x, const double radius, F &&f) const
    {
      std::array<int, dim> lo, hi;
      for (int d = 0; d < dim; ++d)
        {
          const int last = int(n_cells[d]) - 1;
          const int a    = int(std::floor((x[d] - radius - lower[d]) * inverse_cell_size));
          const int b    = int(std::floor((x[d] + radius - lower[d]) * inverse_cell_size));
          lo[d]          = a < 0 ? 0 : (a > last ? last : a);
          hi[d]          = b < 0 ? 0 : (b > last ? last : b);
        }
      for_each_block_range(lo, hi, f);
    }

    std::size_t n_total_cells() const { return cell_start.size() - 1; }

    /// The cells that hold particles, in increasing order (most of a domain box is empty).
    std::size_t   n_occupied_cells() const { return n_occupied; }
    std::uint32_t occupied_cell(const std::size_t k) const { return occupied[k]; }

    /// First and one-past-last sorted index of the particles in a cell.
    std::uint32_t cell_begin(const std::uint32_t cell) const { return cell_start[cell]; }
    std::uint32_t cell_end(const std::uint32_t cell) const { return cell_start[cell + 1]; }

  private:
    /// f(begin, end) for each row of the block of cells [lo, hi] (inclusive, inside the
    /// grid): a row's cells are contiguous in the sorted order.
    template <class F>
    void for_each_block_range(const std::array<int, dim> &lo, const std::array<int, dim> &hi,
                              F &f) const
    {
      if constexpr (dim == 2)
        {
          for (int z = lo[1]; z <= hi[1]; ++z)
            {
              const std::uint32_t row = std::uint32_t(z) * n_cells[0];
              f(cell_start[row + lo[0]], cell_start[row + hi[0] + 1]);
            }
        }
      else
        {
          for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
              {
                const std::uint32_t row =
                  (std::uint32_t(z) * n_cells[1] + std::uint32_t(y)) * n_cells[0];
                f(cell_start[row + lo[0]], cell_start[row + hi[0] + 1]);
              }
        }
    }

    std::array<double, dim>        lower{};
    std::array<std::uint32_t, dim> n_cells{};
    double                         inverse_cell_size = 0;
    unsigned int                   reach             = 1;
    std::vector<std::uint32_t>     cell_start;    // size n_cells + 1
    std::vector<std::uint32_t>     particle_cell; // sorted order
    std::vector<std::uint32_t>     unsorted_cell, permutation;
    // Per thread and cell: particles binned (zero between sorts), then next free slot.
    std::vector<std::uint32_t> counts, offsets;
    // Per thread's range of cells: particles, occupied cells.
    std::vector<std::size_t>   range_total, range_occupied;
    std::vector<std::uint32_t> occupied;
    std::size_t                n_occupied = 0;
  };
} // namespace seiche::sph

// Cell-linked list for the neighbour search: a uniform grid of cells of size 2h/k over a fixed
// domain box, rebuilt every step by a counting sort that also gives the permutation putting
// the particles in cell order (x fastest), so that the cells of one row of a (2k+1)^dim block
// are one contiguous index range. No neighbour lists are stored.
#pragma once

#include <array>
#include <cstdint>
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
      std::array<int, dim> c;
      std::uint32_t        rest = cell;
      for (int d = 0; d < dim; ++d)
        {
          c[d] = int(rest % n_cells[d]);
          rest /= n_cells[d];
        }
      const int k   = int(reach);
      const int xlo = c[0] - k > 0 ? c[0] - k : 0;
      const int xhi = c[0] + k < int(n_cells[0]) - 1 ? c[0] + k : int(n_cells[0]) - 1;
      if constexpr (dim == 2)
        {
          for (int z = c[1] - k; z <= c[1] + k; ++z)
            if (z >= 0 && z < int(n_cells[1]))
              {
                const std::uint32_t row = std::uint32_t(z) * n_cells[0];
                f(cell_start[row + xlo], cell_start[row + xhi + 1]);
              }
        }
      else
        {
          for (int z = c[2] - k; z <= c[2] + k; ++z)
            if (z >= 0 && z < int(n_cells[2]))
              for (int y = c[1] - k; y <= c[1] + k; ++y)
                if (y >= 0 && y < int(n_cells[1]))
                  {
                    const std::uint32_t row =
                      (std::uint32_t(z) * n_cells[1] + std::uint32_t(y)) * n_cells[0];
                    f(cell_start[row + xlo], cell_start[row + xhi + 1]);
                  }
        }
    }

    std::size_t n_total_cells() const { return cell_start.size() - 1; }

  private:
    std::array<double, dim>        lower{};
    std::array<std::uint32_t, dim> n_cells{};
    double                         inverse_cell_size = 0;
    unsigned int                   reach             = 1;
    std::vector<std::uint32_t>     cell_start;    // size n_cells + 1
    std::vector<std::uint32_t>     particle_cell; // sorted order
    std::vector<std::uint32_t>     unsorted_cell, permutation;
  };
} // namespace seiche::sph

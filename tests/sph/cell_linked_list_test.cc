// The cell-linked list finds exactly the pairs a brute-force search finds.
#include <seiche/sph/cell_linked_list.h>

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <numeric>

#include <random>
#include <set>

using namespace seiche::sph;

/// n particles uniformly random in [0, 0.5]^dim, binned into `cells` (support 0.1) over that box.
template <int dim>
std::array<std::vector<double>, dim> random_particles(const std::size_t n, const unsigned int seed,
                                                      const unsigned int   cells_per_support,
                                                      CellLinkedList<dim> &cells)
{
  std::mt19937                           rng(seed);
  std::uniform_real_distribution<double> u(0., 0.5);
  std::array<std::vector<double>, dim>   x;
  for (int d = 0; d < dim; ++d)
    for (std::size_t i = 0; i < n; ++i)
      x[d].push_back(u(rng));
  std::array<double, dim> lo, hi;
  lo.fill(0.);
  hi.fill(0.5);
  cells.reinit(lo, hi, 0.1, cells_per_support);
  std::array<const double *, dim> c;
  for (int d = 0; d < dim; ++d)
    c[d] = x[d].data();
  EXPECT_EQ(cells.build(c, n), 0u);
  return x;
}

template <int dim>
void check_neighbours(const unsigned int cells_per_support)
{
  const double        support = 0.1;
  const std::size_t   n       = 600;
  CellLinkedList<dim> cells;
  const auto          x = random_particles<dim>(n, 7, cells_per_support, cells);
  const auto &order = cells.order();
  std::set<std::pair<std::uint32_t, std::uint32_t>> found, expected;
  for (std::size_t i = 0; i < n; ++i)
    cells.for_each_neighbour_range(cells.cell_of(i), [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j)
        {
          double r2 = 0;
          for (int d = 0; d < dim; ++d)
            r2 += std::pow(x[d][order[i]] - x[d][order[j]], 2);
          if (j != i && r2 < support * support)
            found.emplace(order[i], order[j]);
        }
    });
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      {
        double r2 = 0;
        for (int d = 0; d < dim; ++d)
          r2 += std::pow(x[d][i] - x[d][j], 2);
        if (j != i && r2 < support * support)
          expected.emplace(i, j);
      }
  EXPECT_GT(expected.size(), n);
  EXPECT_EQ(found, expected);
}

TEST(CellLinkedList, FindsAllPairs2D)
{
  check_neighbours<2>(1);
  check_neighbours<2>(2);
}

TEST(CellLinkedList, FindsAllPairs3D)
{
  check_neighbours<3>(1);
  check_neighbours<3>(2);
}

// The near-box search visits every particle within a radius of any point, the point in or
// near the grid (a radius below and above the cell size, points near the grid's edges), and
// no index twice.
template <int dim>
void check_ranges_near(const double radius)
{
  const std::size_t   n = 800;
  CellLinkedList<dim> cells;
  const auto          x = random_particles<dim>(n, 5, 1, cells);
  std::mt19937        rng(3);
  std::uniform_real_distribution<double> w(-0.02, 0.52);
  const auto &order = cells.order();
  for (int trial = 0; trial < 200; ++trial)
    {
      std::array<double, dim> p;
      for (int d = 0; d < dim; ++d)
        p[d] = w(rng);
      std::multiset<std::uint32_t> visited;
      cells.for_each_range_near(p.data(), radius, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j)
          visited.insert(order[j]);
      });
      for (std::uint32_t i = 0; i < n; ++i)
        {
          double r2 = 0;
          for (int d = 0; d < dim; ++d)
            r2 += std::pow(x[d][i] - p[d], 2);
          if (r2 < radius * radius)
            {
              EXPECT_EQ(visited.count(i), 1u) << "particle " << i << ", trial " << trial;
            }
        }
      for (const std::uint32_t i : visited)
        EXPECT_EQ(visited.count(i), 1u);
    }
}

TEST(CellLinkedList, RangesNearAPointHoldItsNeighbours)
{
  check_ranges_near<2>(0.015);
  check_ranges_near<2>(0.13);
  check_ranges_near<3>(0.015);
  check_ranges_near<3>(0.13);
}

TEST(CellLinkedList, ReportsParticlesOutsideTheDomain)
{
  CellLinkedList<2> cells;
  cells.reinit({0., 0.}, {1., 1.}, 0.1, 1);
  const std::vector<double> x = {0.5, 1.5}, z = {0.5, 0.5};
  EXPECT_EQ(cells.build({x.data(), z.data()}, 2), 1u);
}

// The parallel sort gives the order of a serial stable counting sort on any thread count.
TEST(CellLinkedList, ParallelSortIsStable)
{
  const std::size_t n = 9000; // above the parallel threshold
  std::mt19937      rng(11);
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<double> x(n), z(n);
  for (std::size_t i = 0; i < n; ++i)
    {
      x[i] = u(rng);
      z[i] = u(rng);
    }
  CellLinkedList<2> cells;
  cells.reinit({0., 0.}, {1., 1.}, 0.05, 1);
  std::vector<std::uint32_t> expected(n);
  std::iota(expected.begin(), expected.end(), 0u);
  const auto cell = [&](const std::uint32_t i) {
    const double p[2] = {x[i], z[i]};
    return cells.cell_containing(p);
  };
  std::stable_sort(expected.begin(), expected.end(),
                   [&](const std::uint32_t a, const std::uint32_t b) { return cell(a) < cell(b); });
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2, 3, 4})
    {
      omp_set_num_threads(threads);
      ASSERT_EQ(cells.build({x.data(), z.data()}, n), 0u);
      EXPECT_EQ(cells.order(), expected) << threads << " threads";
      for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(cells.cell_of(i), cell(expected[i]));
      std::size_t                total = 0;
      std::vector<std::uint32_t> occupied, listed;
      for (std::uint32_t c = 0; c < cells.n_total_cells(); ++c)
        {
          EXPECT_EQ(cells.cell_begin(c), total);
          total = cells.cell_end(c);
          if (cells.cell_end(c) > cells.cell_begin(c))
            occupied.push_back(c);
        }
      EXPECT_EQ(total, n);
      for (std::size_t k = 0; k < cells.n_occupied_cells(); ++k)
        listed.push_back(cells.occupied_cell(k));
      EXPECT_EQ(listed, occupied) << threads << " threads";
    }
  omp_set_num_threads(saved);
}

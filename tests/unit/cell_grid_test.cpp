// CellGrid: the screened neighbour walk (for_each_within) visits exactly the particles within
// the support, in the order of the plain walk, also when more of them than its buffer holds
// crowd around one particle; particles outside the grid are parked and never visited.
// The grid is built on one thread: unit tests also run under TSan, which cannot see libgomp's
// barriers; the parallel build is covered by the solver tests (identical results for 1 and 2
// threads) under release and asan-ubsan.
#include "sph/cell_grid.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace landslide::sph {
namespace {

using Pairs = std::vector<std::pair<std::size_t, double>>;

Pairs plain_walk(const CellGrid<2>& grid, const std::vector<Vec<2>>& x, std::size_t i, double support2) {
  Pairs out;
  grid.for_each_neighbour(i, [&](std::size_t j) {
    const double r2 = (x[i] - x[j]).squaredNorm();
    if (j != i && r2 < support2) out.emplace_back(j, r2);
  });
  return out;
}

Pairs screened_walk(const CellGrid<2>& grid, const std::vector<Vec<2>>& x, std::size_t i, double support2) {
  Pairs out;
  grid.for_each_within(i, x.data(), support2, [&](std::size_t j, double r2) { out.emplace_back(j, r2); });
  return out;
}

std::size_t brute_force_count(const std::vector<Vec<2>>& x, std::size_t i, double support2) {
  std::size_t count = 0;
  for (std::size_t j = 0; j < x.size(); ++j) count += j != i && (x[i] - x[j]).squaredNorm() < support2;
  return count;
}

TEST(CellGrid, ScreenedWalkMatchesThePlainWalkAndTheBruteForce) {
  const double h = 0.013, support2 = 4 * h * h;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<2>> x;
  for (int k = 0; k < 3000; ++k) x.emplace_back(0.5 * u(rng), 0.3 * u(rng));
  // A clump of 150 particles within h of one point: more neighbours than the 64-entry buffer.
  for (int k = 0; k < 150; ++k) x.emplace_back(0.25 + 0.5 * h * u(rng), 0.15 + 0.5 * h * u(rng));
  CellGrid<2> grid(Vec<2>(0.0, 0.0), Vec<2>(0.5, 0.3), h, x.size(), 2);
  ASSERT_EQ(grid.build(x.data(), x.size()), 0);
  std::size_t most = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Pairs screened = screened_walk(grid, x, i, support2);
    ASSERT_EQ(screened, plain_walk(grid, x, i, support2)) << "particle " << i;
    ASSERT_EQ(screened.size(), brute_force_count(x, i, support2)) << "particle " << i;
    most = std::max(most, screened.size());
  }
  EXPECT_GT(most, 128u) << "the clump must overflow the buffer more than once";
}

TEST(CellGrid, ParticlesOutsideAreParkedAndNeverVisited) {
  const double h = 0.1;
  std::vector<Vec<2>> x = {{0.5, 0.5}, {0.55, 0.5}, {1.5, 0.5}, {0.5, -0.2}};
  CellGrid<2> grid(Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), h, x.size(), 2);
  EXPECT_EQ(grid.build(x.data(), x.size()), 2);
  EXPECT_FALSE(grid.parked(0));
  EXPECT_TRUE(grid.parked(2));
  EXPECT_TRUE(grid.parked(3));
  const Pairs near = screened_walk(grid, x, 0, 100.0);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].first, 1u);
  EXPECT_NEAR(near[0].second, 0.05 * 0.05, 1e-15);
}

}  // namespace
}  // namespace landslide::sph

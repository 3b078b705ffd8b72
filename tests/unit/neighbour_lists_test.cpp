// NeighbourLists: each particle lists exactly the partners within the reach, in the group its
// classifier gives, each group in storage order whatever the cell walk's order; parked
// particles neither list nor are listed; a rebuild after a move reproduces a fresh build.
// Built on one thread (TSan cannot see libgomp's barriers; see cell_grid_test.cpp).
#include "sph/neighbour_lists.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace landslide::sph {
namespace {

using Lists = NeighbourLists<2, 2>;

// Group 0: partners with an even index, 1: odd; particle 0 lists no odd partner (−1).
int parity_group(std::size_t i, std::size_t j) { return (j % 2 == 1 && i == 0) ? -1 : static_cast<int>(j % 2); }

std::vector<std::int32_t> brute_force(const std::vector<Vec<2>>& x, std::size_t i, double reach2, int group) {
  std::vector<std::int32_t> out;
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (j != i && (x[i] - x[j]).squaredNorm() < reach2 && parity_group(i, j) == group) {
      out.push_back(static_cast<std::int32_t>(j));
    }
  }
  return out;
}

std::vector<std::int32_t> listed(const Lists& lists, std::size_t i, int group) {
  const auto r = lists.group(i, group);
  return {r.begin(), r.end()};
}

TEST(NeighbourLists, ListEveryPartnerWithinTheReachByGroupInStorageOrder) {
  const double h = 0.013, reach2 = (2.2 * h) * (2.2 * h);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<2>> x;
  for (int k = 0; k < 2000; ++k) x.emplace_back(0.4 * u(rng), 0.3 * u(rng));
  // Cells of 1.1 h searched two deep reach the lists' 2.2 h.
  CellGrid<2> grid(Vec<2>(0.0, 0.0), Vec<2>(0.4, 0.3), 1.1 * h, x.size(), 2);
  ASSERT_EQ(grid.build(x.data(), x.size()), 0);
  Lists lists(x.size());
  lists.build(grid, x.data(), reach2, 1, [](std::size_t) { return true; }, parity_group);
  std::size_t total = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int g = 0; g < 2; ++g) {
      ASSERT_EQ(listed(lists, i, g), brute_force(x, i, reach2, g)) << "particle " << i << " group " << g;
      total += listed(lists, i, g).size();
    }
  }
  EXPECT_EQ(lists.pairs(), total);
  EXPECT_TRUE(lists.group(0, 1).empty());
  EXPECT_GE(lists.bytes(), total * sizeof(std::int32_t));
}

TEST(NeighbourLists, ParkedParticlesNeitherListNorAreListed) {
  // Particle 2 is outside the grid, particle 3 does not gather.
  const std::vector<Vec<2>> x = {{0.50, 0.50}, {0.52, 0.50}, {1.50, 0.50}, {0.54, 0.50}};
  CellGrid<2> grid(Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), 0.1, x.size(), 2);
  ASSERT_EQ(grid.build(x.data(), x.size()), 1);
  Lists lists(x.size());
  lists.build(grid, x.data(), 0.04, 1, [](std::size_t i) { return i != 3; },
              [](std::size_t, std::size_t) { return 0; });
  EXPECT_EQ(listed(lists, 0, 0), (std::vector<std::int32_t>{1, 3}));
  EXPECT_EQ(listed(lists, 1, 0), (std::vector<std::int32_t>{0, 3}));
  EXPECT_TRUE(lists.group(2, 0).empty());
  EXPECT_TRUE(lists.group(3, 0).empty());
  EXPECT_EQ(lists.pairs(), 4u);
}

TEST(NeighbourLists, RefuseAGridThatDoesNotReachAsFar) {
  const std::vector<Vec<2>> x = {{0.5, 0.5}};
  CellGrid<2> grid(Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), 0.1, x.size(), 2);
  grid.build(x.data(), x.size());
  Lists lists(x.size());
  EXPECT_THROW(lists.build(grid, x.data(), 0.21 * 0.21, 1, [](std::size_t) { return true; },
                           [](std::size_t, std::size_t) { return 0; }),
               std::logic_error);
}

TEST(NeighbourLists, ARebuildAfterAMoveEqualsAFreshBuild) {
  const double h = 0.02, reach2 = (2.2 * h) * (2.2 * h);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<2>> x;
  for (int k = 0; k < 800; ++k) x.emplace_back(0.1 + 0.3 * u(rng), 0.1 + 0.3 * u(rng));
  CellGrid<2> grid(Vec<2>(0.0, 0.0), Vec<2>(0.5, 0.5), 1.1 * h, x.size(), 2);
  Lists reused(x.size());
  grid.build(x.data(), x.size());
  reused.build(grid, x.data(), reach2, 1, [](std::size_t) { return true; }, parity_group);
  // Crowd every particle towards the centre: the lists need more entries than before.
  for (auto& p : x) p = Vec<2>(0.25, 0.25) + 0.5 * (p - Vec<2>(0.25, 0.25));
  grid.build(x.data(), x.size());
  reused.build(grid, x.data(), reach2, 1, [](std::size_t) { return true; }, parity_group);
  Lists fresh(x.size());
  fresh.build(grid, x.data(), reach2, 1, [](std::size_t) { return true; }, parity_group);
  ASSERT_EQ(reused.pairs(), fresh.pairs());
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int g = 0; g < 2; ++g) ASSERT_EQ(listed(reused, i, g), listed(fresh, i, g)) << "particle " << i;
  }
}

}  // namespace
}  // namespace landslide::sph

#pragma once
// Verlet neighbour lists with a skin (Verlet 1967; Allen & Tildesley, Computer Simulation of
// Liquids, 2nd ed., §5.3): particle i lists every j ≠ i closer than the kernel support plus a
// skin s. While no particle has moved more than s/2 since the build, every pair inside the
// support is still listed, so the lists are rebuilt only every several steps and a step's pair
// loops skip the cell walk and the screening of non-neighbours.
// Each list is split into groups (the neighbour's phase class, so that every interaction
// loops over its own partners without a phase test) and each group is in storage order: the
// sums a pair loop makes then depend on the storage order alone, not on when the lists were
// built, nor on the thread count or the schedule, so a resumed run (which rebuilds them at its
// first step) still repeats the continuous one bit for bit.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/vec.hpp"

namespace landslide::sph {

// A particle's partners of one group: indices into the particle store.
struct Partners {
  const std::int32_t* first;
  const std::int32_t* last;
  const std::int32_t* begin() const { return first; }
  const std::int32_t* end() const { return last; }
  bool empty() const { return first == last; }
};

template <int D, int Groups>
class NeighbourLists {
 public:
  using Range = Partners;

  explicit NeighbourLists(std::size_t particles) : start_(particles * Groups + 1, 0) {}

  Range group(std::size_t i, int g) const {
    const std::size_t k = i * Groups + static_cast<std::size_t>(g);
    return {entries_.data() + start_[k], entries_.data() + start_[k + 1]};
  }
  std::size_t pairs() const { return static_cast<std::size_t>(start_.back()); }
  // Bytes the lists hold (entries and offsets), for the memory figures.
  std::size_t bytes() const { return entries_.capacity() * sizeof(std::int32_t) + start_.size() * sizeof(std::uint32_t); }

  // Lists, for every particle i with gathers(i), the particles j ≠ i of the grid's cells around
  // it closer than sqrt(reach2), in group group_of(i, j) (−1: not listed). Parked particles are
  // neither listed nor given a list. Two passes (count, then fill) over the same cells; the
  // entry array grows only when a build needs more than any before it. The grid's walk must
  // reach as far as the lists (a grid of cells h searched two deep reaches 2h, not 2h + skin).
  template <typename Gathers, typename GroupOf>
  void build(const CellGrid<D>& grid, const Vec<D>* x, double reach2, int threads,
             Gathers&& gathers, GroupOf&& group_of) {
    if (grid.reach() * grid.reach() < reach2) {
      throw std::logic_error("neighbour lists: the grid's walk does not reach the lists' reach");
    }
    const std::size_t n = start_.size() / Groups;
    auto each = [&](std::size_t i, auto&& f) {
      if (grid.parked(i) || !gathers(i)) return;
      const Vec<D> xi = x[i];
      grid.for_each_neighbour(i, [&](std::size_t j) {
        if (j == i || (xi - x[j]).squaredNorm() >= reach2) return;
        const int g = group_of(i, j);
        if (g >= 0) f(j, g);
      });
    };
    // Pass 1: each slot counts its group; the prefix sum turns counts into starts.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t count[Groups] = {};
      each(i, [&](std::size_t, int g) { ++count[g]; });
      for (int g = 0; g < Groups; ++g) start_[i * Groups + static_cast<std::size_t>(g) + 1] = count[g];
    }
    start_[0] = 0;
    std::uint64_t total = 0;
    for (std::size_t k = 1; k < start_.size(); ++k) {
      total += start_[k];
      if (total > kMaxPairs) throw std::length_error("neighbour lists: more than 2^32 - 1 pairs");
      start_[k] = static_cast<std::uint32_t>(total);
    }
    if (entries_.size() < pairs()) entries_.resize(pairs() + pairs() / 4);
    // Pass 2: fill, then put each group in storage order. Storage follows the cells (sorted every
    // few steps), so a group comes nearly in order and an insertion sort is close to one pass.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t cursor[Groups];
      for (int g = 0; g < Groups; ++g) cursor[g] = start_[i * Groups + static_cast<std::size_t>(g)];
      each(i, [&](std::size_t j, int g) { entries_[static_cast<std::size_t>(cursor[g]++)] = static_cast<std::int32_t>(j); });
      for (int g = 0; g < Groups; ++g) {
        std::int32_t* b = entries_.data() + start_[i * Groups + static_cast<std::size_t>(g)];
        std::int32_t* e = entries_.data() + cursor[g];
        for (std::int32_t* k = b + 1; k < e; ++k) {
          const std::int32_t v = *k;
          std::int32_t* m = k;
          for (; m > b && *(m - 1) > v; --m) *m = *(m - 1);
          *m = v;
        }
      }
    }
  }

 private:
  static constexpr std::uint64_t kMaxPairs = 0xffffffffu;
  std::vector<std::uint32_t> start_;  // particle i's group g: [start_[i·G + g], start_[i·G + g + 1])
  std::vector<std::int32_t> entries_;
};

// Calls f(j, xᵢ − xⱼ, r²) for each listed partner j closer than sqrt(support2) to xi, in the
// list's order: the lists hold partners out to the support plus the skin.
template <int D, typename F>
void for_each_within(Partners partners, const Vec<D>* x, const Vec<D>& xi, double support2, F&& f) {
  for (const std::int32_t k : partners) {
    const auto j = static_cast<std::size_t>(k);
    const Vec<D> xij = xi - x[j];
    const double r2 = xij.squaredNorm();
    if (r2 < support2) f(j, xij, r2);
  }
}

}  // namespace landslide::sph

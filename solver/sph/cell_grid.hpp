#pragma once
// Cell-linked neighbour grid: cells over a padded box, searched `span` cells deep so that
// span · cell edge ≥ the reach wanted; a counting sort lists particle indices by cell, and a
// walk visits the (2·span + 1)^D neighbouring cells' index ranges. The run's pair loops use the
// Verlet lists built on it (neighbour_lists.hpp); a probe may walk a grid of its own. The
// cells of a row are consecutive in the sorted list, so each row is one contiguous range.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sph/vec.hpp"

namespace landslide::sph {

template <int D>
class CellGrid {
 public:
  // `span`: cells searched on each side, so that span · cell_size ≥ the kernel support.
  CellGrid(const Vec<D>& lo, const Vec<D>& hi, double cell_size, std::size_t particles, int span = 1)
      : lo_(lo), size_(cell_size), span_(span) {
    inv_size_ = 1.0 / cell_size;
    std::size_t total = 1;
    for (int a = 0; a < D; ++a) {
      dims_[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) * inv_size_)) + 1;
      total *= static_cast<std::size_t>(dims_[a]);
    }
    // One extra bucket past the last cell parks particles outside the grid; neighbour
    // loops never visit it.
    start_.assign(total + 2, 0);
    cell_of_.assign(particles, 0);
    sorted_.assign(particles, 0);
  }

  std::size_t cell_count() const { return start_.size() - 2; }
  bool parked(std::size_t i) const { return static_cast<std::size_t>(cell_of_[i]) == cell_count(); }
  int dim(int a) const { return dims_[a]; }
  double cell_size() const { return size_; }
  // The distance every walk is sure to reach: span cells from the particle's own cell.
  double reach() const { return span_ * size_; }

  // Cell index of a position, or -1 outside the grid.
  std::int64_t cell_index(const Vec<D>& x) const {
    std::int64_t idx = 0, stride = 1;
    for (int a = 0; a < D; ++a) {
      const double c = std::floor((x[a] - lo_[a]) * inv_size_);
      if (!(c >= 0.0 && c < dims_[a])) return -1;
      idx += static_cast<std::int64_t>(c) * stride;
      stride *= dims_[a];
    }
    return idx;
  }

  // Bins the particles; returns how many are outside the grid (they are parked). The cells
  // are found in parallel (the floors are most of the cost); the counting sort is serial.
  std::int64_t build(const Vec<D>* x, std::size_t n, int threads = 1) {
    return build(x, n, threads, [](std::size_t) { return false; });
  }

  // The same, parking as well every particle i for which keep_out(i) holds wherever it is.
  template <typename KeepOut>
  std::int64_t build(const Vec<D>* x, std::size_t n, int threads, KeepOut&& keep_out) {
    std::int64_t outside = 0;
    const auto parked_cell = static_cast<std::int32_t>(cell_count());
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : outside)
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t c = keep_out(i) ? -1 : cell_index(x[i]);
      outside += c < 0;
      cell_of_[i] = c < 0 ? parked_cell : static_cast<std::int32_t>(c);
    }
    std::fill(start_.begin(), start_.end(), 0);
    for (std::size_t i = 0; i < n; ++i) ++start_[static_cast<std::size_t>(cell_of_[i]) + 1];
    for (std::size_t c = 0; c <= cell_count(); ++c) start_[c + 1] += start_[c];
    // Stable counting sort: particles keep their storage order within a cell. Each cell's
    // start serves as its write cursor and ends up at the next cell's start; one shift
    // restores it (no second array of cells).
    for (std::size_t i = 0; i < n; ++i) {
      sorted_[static_cast<std::size_t>(start_[static_cast<std::size_t>(cell_of_[i])]++)] = static_cast<std::int32_t>(i);
    }
    for (std::size_t c = cell_count() + 1; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
    return outside;
  }

  const std::vector<std::int32_t>& sorted() const { return sorted_; }
  std::int32_t cell_of(std::size_t i) const { return cell_of_[i]; }

  // Calls f(j) for every particle j in the (2·span + 1)^D cells around particle i's cell.
  template <typename F>
  void for_each_neighbour(std::size_t i, F&& f) const {
    const std::int64_t c = cell_of_[i];
    const std::int64_t s = span_;
    if constexpr (D == 2) {
      const std::int64_t cx = c % dims_[0], cy = c / dims_[0];
      const std::int64_t x0 = std::max<std::int64_t>(cx - s, 0), x1 = std::min<std::int64_t>(cx + s, dims_[0] - 1);
      for (std::int64_t y = std::max<std::int64_t>(cy - s, 0); y <= cy + s && y < dims_[1]; ++y) {
        const std::int32_t b = start_[static_cast<std::size_t>(y * dims_[0] + x0)];
        const std::int32_t e = start_[static_cast<std::size_t>(y * dims_[0] + x1 + 1)];
        for (std::int32_t k = b; k < e; ++k) f(static_cast<std::size_t>(sorted_[static_cast<std::size_t>(k)]));
      }
    } else {
      const std::int64_t nx = dims_[0], ny = dims_[1];
      const std::int64_t cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
      const std::int64_t x0 = std::max<std::int64_t>(cx - s, 0), x1 = std::min<std::int64_t>(cx + s, nx - 1);
      for (std::int64_t z = std::max<std::int64_t>(cz - s, 0); z <= cz + s && z < dims_[2]; ++z) {
        for (std::int64_t y = std::max<std::int64_t>(cy - s, 0); y <= cy + s && y < ny; ++y) {
          const std::int64_t row = (z * ny + y) * nx;
          const std::int32_t b = start_[static_cast<std::size_t>(row + x0)];
          const std::int32_t e = start_[static_cast<std::size_t>(row + x1 + 1)];
          for (std::int32_t k = b; k < e; ++k) f(static_cast<std::size_t>(sorted_[static_cast<std::size_t>(k)]));
        }
      }
    }
  }

  // Calls f(j, r2) for every particle j ≠ i closer to x[i] than sqrt(support2), in the order of
  // for_each_neighbour. Candidates are screened into a small buffer first, without a branch
  // per candidate: once a flow is disordered the in/out test is a coin toss, and its branch
  // mispredictions cost as much as the pair work (the reference dam break's pair loop took 50 %
  // longer per step at t = 0.5–1 s than on the initial lattice).
  template <typename F>
  void for_each_within(std::size_t i, const Vec<D>* x, double support2, F&& f) const {
    constexpr int kBuffer = 64;
    std::int32_t near[kBuffer];
    double near_r2[kBuffer];
    int count = 0;
    const Vec<D> xi = x[i];
    auto flush = [&] {
      for (int k = 0; k < count; ++k) f(static_cast<std::size_t>(near[k]), near_r2[k]);
      count = 0;
    };
    for_each_neighbour(i, [&](std::size_t j) {
      const double r2 = (xi - x[j]).squaredNorm();
      near[count] = static_cast<std::int32_t>(j);
      near_r2[count] = r2;
      count += static_cast<int>((r2 < support2) & (j != i));
      if (count == kBuffer) flush();
    });
    flush();
  }

 private:
  Vec<D> lo_;
  double size_, inv_size_;
  int span_;
  int dims_[D];
  std::vector<std::int32_t> start_, cell_of_, sorted_;
};

}  // namespace landslide::sph

#pragma once
// Small fixed-size vectors for D = 2 or 3. DontAlign because they are mapped onto the
// interleaved components of particle fields, whose storage is only 8-byte aligned.
#include <Eigen/Core>

namespace landslide::sph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1, Eigen::DontAlign>;

// Single precision, for stored rates (particle_fields.hpp): read with .template cast<double>().
template <int D>
using VecF = Eigen::Matrix<float, D, 1, Eigen::DontAlign>;

template <int D>
Vec<D> gravity_vector(double gx, double gy, double gz) {
  Vec<D> g;
  g[0] = gx;
  g[1] = gy;
  if constexpr (D == 3) g[2] = gz;
  return g;
}

// Whether x lies in the box [lo, hi], faces included (false for a NaN coordinate).
template <int D>
bool in_box(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) {
  for (int a = 0; a < D; ++a) {
    if (!(x[a] >= lo[a] && x[a] <= hi[a])) return false;
  }
  return true;
}

// The vertical axis: y in 2D and 3D (z is the cross-channel axis of 3D scenes).
inline constexpr int kVertical = 1;

}  // namespace landslide::sph

#pragma once
// Continuity equation (Monaghan 1992), the pair contribution to particle i:
//   dρᵢ/dt += mⱼ (vᵢ − vⱼ)·∇ᵢWᵢⱼ
#include "sph/vec.hpp"

namespace landslide::physics {

template <int D>
inline double continuity_rate(double m_j, const sph::Vec<D>& v_ij, const sph::Vec<D>& grad_w) {
  return m_j * v_ij.dot(grad_w);
}

}  // namespace landslide::physics

#pragma once
// Generalised wall boundary (Adami, Hu & Adams 2012, JCP 231:7057), for a dummy wall
// particle w from its fluid neighbours f:
//   p_w = [Σ_f p_f W_wf + (g − a_w)·Σ_f ρ_f (x_w − x_f) W_wf] / Σ_f W_wf,
//   ρ_w from the inverted EOS, and for no-slip v_w = 2 v_wall − Σ_f v_f W_wf / Σ_f W_wf.
// The accumulator below gathers the sums; finish() applies the formula.
#include "sph/vec.hpp"

namespace landslide::physics {

template <int D>
struct AdamiWallSums {
  double w_sum = 0.0;
  double p_sum = 0.0;
  sph::Vec<D> rho_r_sum = sph::Vec<D>::Zero();  // Σ ρ_f (x_w − x_f) W
  sph::Vec<D> v_sum = sph::Vec<D>::Zero();

  void add(double w, double p_f, double rho_f, const sph::Vec<D>& x_wf, const sph::Vec<D>& v_f) {
    w_sum += w;
    p_sum += p_f * w;
    rho_r_sum += (rho_f * w) * x_wf;
    v_sum += w * v_f;
  }

  // Wall pressure for a fixed wall (a_w = 0); 0 when no fluid is near.
  double pressure(const sph::Vec<D>& g) const {
    return w_sum > 0.0 ? (p_sum + g.dot(rho_r_sum)) / w_sum : 0.0;
  }
  // No-slip dummy velocity for a wall moving at v_wall.
  sph::Vec<D> no_slip_velocity(const sph::Vec<D>& v_wall) const {
    return w_sum > 0.0 ? sph::Vec<D>(2.0 * v_wall - v_sum / w_sum) : v_wall;
  }
};

}  // namespace landslide::physics

#pragma once
// Soil against a wall of dummy particles (docs/physics.md §1.5). The wall particles carry the stress
// extrapolated from the soil (Adami-type, with the gravity correction on the normal stresses):
//   σ_w = [Σ_s σ_s W_ws − I (g·Σ_s ρ_s (x_w − x_s) W_ws)] / Σ_s W_ws,
// and each wall pair pushes the soil particle with f_w = m (σᵢ + σ_w)/ρᵢ² ∇ᵢW. With n_w the
// wall particle's own unit normal (out of the solid, from the wall geometry):
//   no-slip: f_w whole, and the walls show the dummy velocity v_w = −Σ v_s W / Σ W to the
//            velocity gradient and the viscosity (Bui's extrapolated no-slip; walls at rest),
//   free-slip: only the normal push (f_w·n_w) n_w, and only the normal part of vᵢ − v_w in
//            the velocity gradient and the viscosity (the wall resists approach, not shear),
//   Coulomb: a contact. The net push N = Σ (f_w·n_w) n_w acts only when it presses
//            (N·Σn_w > 0): a wall that pulled would hold soil in tension, and friction on the
//            pressing particles alone would then add up to more than tanδ × the weight. Where
//            it presses, friction resists the slip v_t = v − (v·n) n, n = N/|N|:
//            a_f = −min(tanδ |N|, |v_t|/Δt) v_t/|v_t|; the Δt cap keeps friction from
//            reversing the slip within one step (stick is the limit |v_t| → 0).
//            Free-slip stays two-sided: it also serves as a symmetry plane.
#include <algorithm>
#include <cmath>

#include "physics/stress_tensor.hpp"
#include "sph/vec.hpp"

namespace landslide::physics {

template <int D>
struct SoilWallSums {
  double w_sum = 0.0;
  double stress_sum[kStressComponents<D>] = {};
  sph::Vec<D> rho_r_sum = sph::Vec<D>::Zero();  // Σ ρ_s (x_w − x_s) W
  sph::Vec<D> v_sum = sph::Vec<D>::Zero();

  void add(double w, const double* stress_s, double rho_s, const sph::Vec<D>& x_ws, const sph::Vec<D>& v_s) {
    w_sum += w;
    for (int c = 0; c < kStressComponents<D>; ++c) stress_sum[c] += w * stress_s[c];
    rho_r_sum += (rho_s * w) * x_ws;
    v_sum += w * v_s;
  }

  // Extrapolated wall stress (packed); zero with no soil near.
  void stress(const sph::Vec<D>& g, double* out) const {
    for (int c = 0; c < kStressComponents<D>; ++c) out[c] = w_sum > 0.0 ? stress_sum[c] / w_sum : 0.0;
    if (w_sum <= 0.0) return;
    const double dp = g.dot(rho_r_sum) / w_sum;  // the hydrostatic-like increase of pressure
    for (int c = 0; c < (D == 2 ? 2 : 3); ++c) out[c] -= dp;
    if constexpr (D == 2) out[3] -= dp;
  }
  sph::Vec<D> no_slip_velocity() const { return w_sum > 0.0 ? sph::Vec<D>(-v_sum / w_sum) : sph::Vec<D>::Zero(); }
};

// The Coulomb friction acceleration for a slip velocity v_t and a normal push a_n (≥ 0 presses).
template <int D>
sph::Vec<D> coulomb_friction(const sph::Vec<D>& v_t, double a_n, double mu, double dt) {
  const double slip = v_t.norm();
  if (slip <= 0.0 || a_n <= 0.0 || mu <= 0.0) return sph::Vec<D>::Zero();
  const double a = std::min(mu * a_n, dt > 0.0 ? slip / dt : mu * a_n);
  return (-a / slip) * v_t;
}

}  // namespace landslide::physics

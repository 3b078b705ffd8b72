#pragma once
// Stress diffusion against checkerboard stress in soil (SPHinXsys `StressDiffusion`;
// docs/physics.md §1.3), the pair contribution to dσᵢ/dt:
//   2ζ h c_s Vⱼ [σᵢ − σⱼ − Δσ_geo] (∂W/∂r) / (r + 0.01h),
//   Δσ_geo = ρ0 |g| (yᵢ − yⱼ) diag(K0, 1, K0)  (the lithostatic gradient is not diffused),
// with ∂W/∂r = F r for ∇ᵢWᵢⱼ = F xᵢⱼ. Works on packed stresses (stress_tensor.hpp).
// Consistent form (add_consistent): the pair difference corrected by the renormalised stress
// gradients of both particles (renormalised_gradient.hpp), as δ-SPH corrects its density
// diffusion (Antuono et al. 2010, Comput. Phys. Commun. 181:532):
//   σᵢ − σⱼ − ½ (⟨∇σ⟩ᵢ + ⟨∇σ⟩ⱼ)·xᵢⱼ   in place of   σᵢ − σⱼ − Δσ_geo.
// It vanishes for any linear stress field, so it leaves the bending stress of a cohesive
// cantilever and the geostatic gradient alone at free surfaces too, where the plain form's
// one-sided sums relax them (the cantilever then creeps); a checkerboard, whose renormalised
// gradient is zero, is diffused as before.
#include "physics/stress_tensor.hpp"

namespace landslide::physics {

template <int D>
struct StressDiffusion {
  double coefficient;  // 2 ζ h c_s
  double h;

  // geo = ρ0 |g| (yᵢ − yⱼ); adds to the packed rate.
  void add(double* rate, const double* si, const double* sj, double geo, double k0, double grad_factor, double r,
           double volume_j) const {
    const double scale = coefficient * volume_j * grad_factor * r / (r + 0.01 * h);
    if constexpr (D == 2) {
      rate[0] += scale * (si[0] - sj[0] - k0 * geo);
      rate[1] += scale * (si[1] - sj[1] - geo);
      rate[2] += scale * (si[2] - sj[2]);
      rate[3] += scale * (si[3] - sj[3] - k0 * geo);
    } else {
      // Vertical is y (index 1); both horizontal normals take K0.
      rate[0] += scale * (si[0] - sj[0] - k0 * geo);
      rate[1] += scale * (si[1] - sj[1] - geo);
      rate[2] += scale * (si[2] - sj[2] - k0 * geo);
      for (int c = 3; c < 6; ++c) rate[c] += scale * (si[c] - sj[c]);
    }
  }

  // gi, gj: the renormalised gradients, D values per packed component (component c at
  // g[c·D .. c·D + D)); xij = xᵢ − xⱼ.
  void add_consistent(double* rate, const double* si, const double* sj, const double* gi, const double* gj,
                      const sph::Vec<D>& xij, double grad_factor, double r, double volume_j) const {
    const double scale = coefficient * volume_j * grad_factor * r / (r + 0.01 * h);
    for (int c = 0; c < kStressComponents<D>; ++c) {
      double along = 0.0;
      for (int d = 0; d < D; ++d) along += (gi[c * D + d] + gj[c * D + d]) * xij[d];
      rate[c] += scale * (si[c] - sj[c] - 0.5 * along);
    }
  }
};

}  // namespace landslide::physics

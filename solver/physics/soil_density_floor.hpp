#pragma once
// A floor under a Drucker–Prager soil particle's density, applied after every update of ρ by
// the soil's continuity:
//   ρₛ ← max(ρₛ, κ ρₛ₀),   κ = numerics.soil_density_floor (default 0.25, 0 = off).
// Why: the soil's continuity sees soil and walls only, so a grain that drifts away from the
// slide thins without bound while its stress sits at the apex (zero), and nothing in the
// Drucker–Prager model pushes back. Its volume mₛ/ρₛ then enters every neighbour's velocity
// gradient Σⱼ (mⱼ/ρⱼ) vᵢⱼ ⊗ ∇Wᵢⱼ: at ρₛ = 0.01 ρₛ₀ it counts as a hundred particles, its
// neighbours' strain rates and stresses follow its motion alone, and the run blows up. That
// is how the slow slide (V8) at Δx = 1 cm with the drainage of trapped water stopped at
// 1.76 s: a grain traded down into a pocket of loosened soil thinned from 412 kg/m³ at its
// trade (1.7195 s) to 23 at 1.7605 s, and the water beside it ran away (docs/notes/water_enclosed_by_slide.md).
// At κ ρₛ₀ the grains of a particle fill a quarter of their initial bulk volume, far looser
// than any granular skeleton (a sand's loosest packing is about 0.8 of its densest), so the
// floor is a numerical guard, not a model of loose soil: it bounds a neighbour's weight in the
// gradients at 1/κ = 4 lattice volumes. κ = 0.25 sits below the lowest soil density in any
// snapshot of the report's runs (0.306 ρₛ₀, splash thrown off the fast slide, which stops
// thinning once it is alone); three of them rerun with it gave identical summaries. Ours;
// tiSPHi clamps soil at ρₛ₀ itself (docs/physics.md §4), which would change every loosening slide.
#include <algorithm>

namespace landslide::physics {

struct SoilDensityFloor {
  double floor = 0.0;  // κ ρₛ₀, kg/m³; 0 = off

  static SoilDensityFloor of(double ratio, double rho0) { return {ratio * rho0}; }
  double apply(double rho) const { return std::max(rho, floor); }
};

}  // namespace landslide::physics

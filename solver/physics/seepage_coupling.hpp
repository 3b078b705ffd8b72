#pragma once
// Seepage (mixture) coupling between water and a permeable soil slide, docs/physics.md §1.4 option A
// (Bui, Sako & Fukagawa 2007; Bui & Fukagawa 2013). Water and soil are interpenetrating
// particle sets; per unit mixture volume
//   water: n ρ_w dv_w/dt = −n ∇p + n ρ_w g − F_d          (+ the water's own viscosity)
//   soil:  ρ̄_s dv_s/dt  = ∇·σ′ − (1 − n) ∇p + ρ̄_s g + F_d,     F_d = β (v_w − v_s),
// σ′ the effective stress, ρ̄_s the soil particles' own (dry bulk) density.
// The water particles carry the partial density ρ̄_w = n ρ_w, from their continuity over water
// (and wall) neighbours only: the soil takes room from the water through the porosity a water
// particle sees, n_i = 1 − Σ_s (1 − n_s) V_s W_is (1 in open water), and the EOS gives p_i from
// the true density ρ̄_i / n_i. Splitting −n∇p = −∇(n p) + p ∇n, the pressure acts through
//   water–water pairs, symmetric:  dv_i/dt −= Σ_j m (n_i p_i/ρ̄_i² + n_j p_j/ρ̄_j²) ∇_iW_ij
//   water–soil pairs (p ∇n):        F_{i←s} = −m (p_i/ρ̄_i) (1 − n_s) V_s ∇_iW_is,  F_{s←i} = −F_{i←s}
// so momentum is conserved pair by pair. The pull's reactions are all the skeleton feels of the
// pore pressure: summed over its water neighbours they are −(1 − n_s) V_s Σ_i V_i p_i ∇_sW_si,
// V_i = m/ρ̄_i, which is its buoyancy −(1 − n)∇p where water fills the kernel around it, and
// where it does not (a dry slide's wet face) the push of the water's pressure on its grains.
// A wall stands in for the pore water it cuts off. (A second, soil–soil −∇((1 − n) p) term on
// top of these, as once here, counts the buoyancy twice.) The pore water's lattice is coarse for
// the kernel (spacing Δx/√n), and on it that sum scatters about the buoyancy, particle by particle.
// Drag, pair form, F_{i←s} = −(m/ρ̄_i) V_s β (v_i − v_s) W_is and F_{s←i} = −F_{i←s}, with
//   Darcy (hydraulic conductivity k given): β = n² ρ_w g / k,
//   Ergun (grain diameter d given):         β = 150 μ (1 − n)² / (n² d²) + 1.75 (1 − n) ρ_w |v_i − v_s| / (n d),
// n the soil particle's porosity, which follows its density, n = 1 − (1 − n₀) ρ̄_s / ρ̄_s0 (a
// dilating skeleton opens its pores). The drag is stiff: water relaxes to the soil's velocity in
// n ρ_w / β, 0.25 ms for k = 1 mm/s, about one time step. Each pair's drag is therefore scaled by
// (1 − e^{−x}) / x with x = Δt (κ_i + κ_s), κ the sum of a particle's drag rates β V W / ρ̄ (1/s):
// the exact relaxation of a particle pulled at κ toward a fixed velocity, so the drag can at most
// stop the relative motion within a step, never reverse it. Both sides use the same factor, so
// momentum is kept.
#include <algorithm>
#include <cmath>

namespace landslide::physics {

// One slide's permeability.
struct SeepageSoil {
  double porosity0 = 0.0;  // n₀ at the slide's initial density
  double rho0 = 0.0;       // ρ̄_s0
  double conductivity = 0.0;    // k, m/s (Darcy); 0 = Ergun
  double grain_diameter = 0.0;  // d, m (Ergun)

  double porosity(double rho) const { return std::clamp(1.0 - (1.0 - porosity0) * rho / rho0, 0.05, 0.95); }
};

struct SeepageCoupling {
  double water_mass = 0.0;  // m
  double rho_w = 0.0;       // ρ_w, the water's reference density
  double mu_w = 1.0e-3;     // dynamic viscosity, Pa s (Ergun)
  double g = 0.0;           // |g| (Darcy)

  // β, kg/(m³ s), between water and soil of porosity n slipping at |v_w − v_s| = slip.
  double beta(const SeepageSoil& soil, double n, double slip) const {
    if (soil.conductivity > 0.0) return n * n * rho_w * g / soil.conductivity;
    const double d = soil.grain_diameter, s = 1.0 - n;
    return 150.0 * mu_w * s * s / (n * n * d * d) + 1.75 * s * rho_w * slip / (n * d);
  }

  // (1 − e^{−x}) / x, the drag's relaxation over a step (→ 1 as x → 0).
  static double relaxation(double x) { return x < 1e-6 ? 1.0 - 0.5 * x : -std::expm1(-x) / x; }

  // Water particle i's p∇n pull from soil particle s (vol_s = V_s, n_s its porosity), as a
  // multiple of x_is; its drag, a multiple of v_is, is drag_factor.
  double pressure_factor(double p_i, double rho_bar_i, double n_s, double vol_s, double grad_factor) const {
    return -(p_i / rho_bar_i) * (1.0 - n_s) * vol_s * grad_factor;
  }
  static double drag_factor(double beta_is, double vol_s, double w, double rho_bar_i, double relax) {
    return -relax * vol_s * beta_is * w / rho_bar_i;
  }
};

}  // namespace landslide::physics

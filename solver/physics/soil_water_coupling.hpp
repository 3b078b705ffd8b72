#pragma once
// Interface (pressure-continuity) coupling between water and an impermeable soil slide,
// docs/physics.md §1.4 option B. The soil is a moving wall for the water and the water presses on
// the soil's skeleton, through one pair force used by both sides:
//   p̂ₛ  = [Σ_w p_w W_sw + (g − aₛ)·Σ_w ρ_w (xₛ − x_w) W_sw] / Σ_w W_sw,  ρ̂ₛ = ρ(p̂ₛ) from the EOS
//         (Adami, Hu & Adams 2012, JCP 231:7057: a wall moving with the soil particle's own
//         acceleration aₛ; clamped at p̂ₛ ≥ 0 like the fixed walls, so water never sticks to soil)
//   F_{w←s} = m_w [ −m_w (p_w/ρ_w² + p̂ₛ/ρ̂ₛ² + Π_ws) ∇_w W_ws + R(r) x_ws ],   F_{s←w} = −F_{w←s}
// with Π the Monaghan (1992) viscosity on the water–soil relative velocity (water's α and c0)
// and R the short-range wall repulsion (wall_repulsion.hpp). With numerics.
// interface_separation ε (default 1 where water meets a Drucker–Prager slide, scene/defaults.hpp)
// the pressure term of these unlike pairs is raised by
//   G ε (|p_w|/ρ_w² + |p̂ₛ|/ρ̂ₛ²),   G = clamp((max(S_w, Sₛ) − 1/2) / (1/4), 0, 1),
// S a particle's share of its kernel sum that is the other phase (walls count in the total),
// so that a water particle that has crossed into the slide, or a grain out into the water,
// is pushed back, and the phases do not interleave at the particle scale (the idea of
// multi-fluid SPH's interface terms; this form is ours). The gate G keeps the term off at an
// interface that is where it should be: S is 0.32 beside a flat one, so the raised pressure
// there does not act as an extra load that pushes the water off the slide (ungated at ε = 1,
// the slow slide's front travelled 28 % less far in 2 s). S_w is the water's share at the
// last evaluation, Sₛ the soil's at this one, both read by both sides of the pair.
// The soil particle stands in for water of its own lattice volume, as a wall particle does,
// hence m_w on both sides. Both sides evaluate the same expression from the same numbers, so
// the pair's forces cancel to rounding and momentum is conserved; the soil receives F_{s←w}/mₛ.
// The water's continuity sees the soil particle as a boundary moving with vₛ
//   dρ_w/dt += m_w (v_w − vₛ)·∇_w W_ws;
// the soil's own continuity, velocity gradient and stress see soil and walls only.
//
// Submerged soil (Terzaghi's effective stress): the soil's stress is the effective stress σ′,
// and the pore water's pressure p acts on the skeleton as −∇p/ρₛ, one field over soil, water
// and wall neighbours alike, in the pair form of the water's own pressure gradient:
//   dvₛ/dt += −(m_w²/mₛ) Σⱼ (pₛ/ρ̂ₛ² + pⱼ/ρ̂ⱼ²) ∇ₛWₛⱼ        (j soil or wall; water: F_{s←w} above)
// with pₛ = p̂ₛ where the soil touches water and, inside the slide and at the walls, the
// hydrostatic pore pressure ρ_w |g| (d − y)⁺ below the still-water level d (drained: no excess
// pore pressure builds up inside the slide). In still water this is the buoyancy ρ_w g/ρₛ, and
// the geostatic stress the slide starts from uses the buoyant unit weight (ρₛ − ρ_w) g below d.
#include <algorithm>
#include <cmath>

#include "physics/artificial_viscosity.hpp"
#include "physics/tait_eos.hpp"
#include "physics/wall_repulsion.hpp"
#include "sph/vec.hpp"

namespace landslide::physics {

struct SoilWaterInterface {
  double water_mass;  // m_w
  double c0;          // water sound speed, for Π
  ArtificialViscosity viscosity;
  WallRepulsion repulsion;
  TaitEos eos;
  double rho_g;  // ρ_w |g|
  double level;  // still-water level d
  double separation = 0.0;  // ε of the unlike-pair repulsion; 0 = off

  // The separation acts on a pair only where one of the two has crossed into the other
  // phase: S is the other phase's share of a particle's kernel sum (walls count in the total),
  // about 0.3–0.45 on either side of a flat interface, 1 for a particle the other phase
  // surrounds. Off up to S = 0.5, on in full from 0.75.
  static double separation_gate(double share_w, double share_s) {
    const double s = std::max(share_w, share_s);
    return std::clamp((s - 0.5) / 0.25, 0.0, 1.0);
  }

  double pore_pressure(double y) const { return rho_g * std::max(0.0, level - y); }
  // p/ρ̂² of the hydrostatic pore pressure at height y.
  double pore_term(double y) const {
    const double p = pore_pressure(y);
    const double rho = eos.density(p);
    return p / (rho * rho);
  }
  // The pore pressure's acceleration of a soil particle of mass m_s from a soil or wall
  // neighbour, as a multiple of xₛⱼ.
  double pore_factor(double p_over_rho2_s, double p_over_rho2_j, double grad_factor, double m_s) const {
    return -water_mass * water_mass / m_s * (p_over_rho2_s + p_over_rho2_j) * grad_factor;
  }

  // The acceleration of water particle w from soil particle s, as a multiple of x_ws (so the
  // soil's acceleration is −(m_w/mₛ) times this, along the same x_ws). v_dot_x = v_ws·x_ws.
  // gate ∈ [0, 1] scales the separation (see separation_gate).
  double water_factor(double p_over_rho2_w, double p_over_rho2_s, double rho_w, double v_dot_x, double r2, double r,
                      double grad_factor, double gate) const {
    const double pi = viscosity.pi(v_dot_x, r2, c0, rho_w);
    const double pressure =
        p_over_rho2_w + p_over_rho2_s + gate * separation * (std::abs(p_over_rho2_w) + std::abs(p_over_rho2_s));
    return -water_mass * (pressure + pi) * grad_factor + repulsion.factor(r);
  }
};

}  // namespace landslide::physics

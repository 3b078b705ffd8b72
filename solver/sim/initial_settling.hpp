#pragma once
// Initial stress by damped elastic settling (INITIAL_STRESS_SETTLE; docs/physics.md §1.3, "gravity
// loading with viscous damping until kinetic energy ≈ 0", Bui et al. 2008, Nguyen et al. 2017).
//
// The geostatic K0 stress is exact only for a level layer: in a wedge on a slope, or near a
// free face, it is out of balance, and a slide started from it jolts before it moves for any
// physical reason. Settling finds a balanced, admissible stress of the slide's own shape by
// gravity loading: the scene runs a damped pre-phase in which
//   * the settling slides start stress-free, with their own (elasto-plastic) material, so
//     the stress they reach is on or inside the yield surface;
//   * every moving particle's velocity relaxes as v ← v (1 − Δt γ), γ = 2ω₁, critical damping
//     of the slide's lowest shear mode ω₁ = (π/2) c_s / H (H its height, c_s = √(G/ρ));
//   * Coulomb walls hold the soil as no-slip walls (the slide is held until its release, as a
//     gate holds it); free-slip walls stay free-slip (symmetry planes, smooth walls);
//   * stress diffusion is off (it would pull the lateral stress towards the Jáky K0).
// After 3 periods 2π/ω₁ (about 19 e-folds of the slowest mode) each settling particle keeps
// its stress; positions, velocities and densities stay those of the scene (the settlement of
// a stable slide is a fraction ρgH/E of H). A slide that cannot stand creeps, damped, during
// the pre-phase, and starts from the stress of that slightly deformed state.
#include <optional>
#include <string>

#include "scene/scene.hpp"
#include "sim/config.hpp"
#include "sim/setup.hpp"

namespace landslide::sim {

// Replaces the stress of the particles of every SETTLE slide by its settled stress; nullopt
// when no slide asks for it. Throws std::invalid_argument naming the slide if the pre-phase
// stops with a diagnostic, and SetupStopped when the watch says stop (setup.hpp).
std::optional<SettlingSummary> settle_initial_stress(const scene::Scene& s, const Config<2>& c,
                                                     InitialParticles<2>& ip, const SettlingWatch& watch = {});

// "initial stress settled over … before the run (…)", for the CLI and the daemon's job events.
std::string settling_message(const SettlingSummary& summary);

}  // namespace landslide::sim

#pragma once
// The validated defaults, in one place. Values follow docs/physics.md §5; every
// field the schema calls "Default X" takes its X from here.
#include "scene/scene.hpp"

namespace landslide::scene::defaults {

inline constexpr double gravity_y = -9.81;              // m/s^2
inline constexpr double wall_friction_deg = 20.0;       // soil bed friction
inline constexpr double water_density = 1000.0;         // kg/m^3
inline constexpr double water_alpha = 0.02;             // Monaghan α for water
inline constexpr double water_kinematic_viscosity = 1e-6;  // m^2/s
inline constexpr double damping_strength = 10.0;        // 1/s
inline constexpr double bingham_regularisation = 100.0; // s
inline constexpr double sample_interval = 0.01;         // s
// h/Δx, per kernel: the middle of the window where still water's square lattice is a stable rest
// state in 2D (bench/lattice_stability.py: cubic spline 1.20-1.22, Wendland C2 1.98-2.01). In 3D
// the cubic lattice is unstable for every cubic-spline h/Δx in 1.0-2.0, least so at 1.3.
inline constexpr double smoothing_ratio = 1.21;           // cubic spline
inline constexpr double smoothing_ratio_wendland = 2.0;   // Wendland C2
inline constexpr double stable_ratio_cubic_lo = 1.20, stable_ratio_cubic_hi = 1.22;
inline constexpr double stable_ratio_wendland_lo = 1.98, stable_ratio_wendland_hi = 2.01;
inline constexpr double smoothing_ratio_for(Kernel k) {
  return k == Kernel::WendlandC2 ? smoothing_ratio_wendland : smoothing_ratio;
}
inline constexpr double cfl = 0.2;
inline constexpr double density_diffusion_delta = 0.1;
inline constexpr double soil_artificial_viscosity = 0.1;
inline constexpr double xsph_epsilon_interface = 0.5;  // XSPH ε where water meets soil (interface coupling)
inline constexpr double interface_separation = 1.0;    // gated unlike-pair separation ε, same place
inline constexpr double stress_diffusion_zeta = 0.1;
inline constexpr double soil_density_floor = 0.25;  // κ of soil_density_floor.hpp, a fraction of ρₛ₀
inline constexpr double artificial_stress_epsilon = 0.3;
inline constexpr double artificial_stress_exponent = 4.0;
inline constexpr int sort_interval = 10;
inline constexpr int shepard_interval = 20;  // steps between Shepard stress filters (our choice; docs/notes/soil_stress_regularisation.md)
// Sound speed: c0 = max(factor · U_max, factor · sqrt(g H)), docs/physics.md §1.2.
inline constexpr double sound_speed_factor = 10.0;

}  // namespace landslide::scene::defaults

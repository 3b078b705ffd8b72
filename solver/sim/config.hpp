#pragma once
// What a run needs, resolved from a validated scene: the physics plan (only the terms and
// time-step limits the scene needs), numerics, probes and run control, in plain numbers.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "physics/bingham_fluid.hpp"
#include "physics/damping_zone.hpp"
#include "physics/drucker_prager.hpp"
#include "physics/rigid_slide.hpp"
#include "physics/seepage_coupling.hpp"
#include "physics/soil_density_floor.hpp"
#include "scene/scene.hpp"
#include "sph/vec.hpp"

namespace landslide::sim {

struct WaterModel {
  double rho0 = 1000.0;
  double c0 = 0.0;
  double mass = 0.0;  // every water particle: ρ0 Δx^D
  bool laminar = false;
  double alpha = 0.0, beta = 0.0;  // Monaghan
  double nu = 0.0;                 // laminar kinematic viscosity
  scene::DensityDiffusion diffusion = scene::DensityDiffusion::Fourtakas;
  double delta = 0.1;
  double xsph_epsilon = 0.0;  // ε of xsph.hpp; 0 = off
  double interface_separation = 0.0;  // ε of soil_water_coupling.hpp's unlike-pair repulsion; 0 = off
};

// The slide materials a run knows (physics/slide_material.hpp's contract); a new one is its
// own header and one more alternative here.
using SlideLaw = std::variant<physics::DruckerPrager, physics::BinghamFluid, physics::RigidSlide>;

// One slide's constants, resolved once (slide index = the particles' Body): its material law
// and what every material has (mass, the time step's signal speed, the seepage and K0
// constants a Drucker–Prager slide uses). The soil's rates and stress kicks visit `law` once per
// slide, outside their particle loops.
struct SoilMaterial {
  SlideLaw law;
  physics::SeepageSoil seepage;      // Drucker–Prager under the seepage coupling
  double rho0 = 0.0;
  double mass = 0.0;  // ρ0 Δx^D
  double k0 = 0.0;    // 1 − sinφ, for the geostatic stress and the diffusion's correction
  double c_p = 0.0;   // the law's signal speed at ρ0 (P-wave, Bingham: sound), m/s
  physics::SoilDensityFloor density_floor;  // Drucker–Prager only; off for Bingham and rigid slides

  // The rigid body this slide is, or none.
  const physics::RigidSlide* rigid() const { return std::get_if<physics::RigidSlide>(&law); }
  bool skeleton() const {
    return std::visit([](const auto& m) { return std::remove_cvref_t<decltype(m)>::kSkeleton; }, law);
  }
};

// How soil meets one wall (wall index = the wall particles' Body).
struct SoilWallContact {
  scene::WallContact contact = scene::WallContact::Coulomb;
  double mu = 0.0;  // tan δ_w, Coulomb only
};

struct SoilModel {
  std::vector<SoilMaterial> materials;  // per slide; empty entries never occur for soil bodies
  std::vector<SoilWallContact> walls;   // per wall
  double alpha = 0.0;                   // soil artificial viscosity α_Π (β = 0)
  double zeta = 0.0;                    // stress diffusion ζ; 0 = off
  double c_max = 0.0;                   // largest P-wave (Bingham: sound) speed of the slides
  double nu_max = 0.0;                  // largest Bingham μ_max/ρ0, for the viscous time step
  double artificial_stress_epsilon = 0.0, artificial_stress_exponent = 0.0;
};

// The terms a scene switches on. A water-only scene costs exactly a water solver.
struct PhysicsPlan {
  bool water = false;
  bool damping = false;
  bool soil = false;
  bool soil_stress_diffusion = false;
  bool soil_consistent_diffusion = false;  // ... corrected by renormalised stress gradients
  bool soil_density_floor = false;     // a Drucker–Prager slide's ρ is floored (soil_density_floor.hpp)
  bool soil_artificial_stress = false;  // Monaghan–Gray, for cohesive soil
  bool soil_shepard = false;            // Shepard stress filter every shepard_interval steps
  bool bingham = false;                 // a slide is a regularised Bingham fluid
  bool rigid = false;                   // a slide is a rigid body (prescribed or sliding freely)
  bool rigid_free = false;              // ... sliding freely: the body's sum and wall contact
  bool soil_water = false;              // both phases, coupled: interface (B) unless seepage
  bool seepage = false;                 // seepage coupling (A) instead of the interface
  bool separation = false;              // ... interface, with the unlike-pair separation on
  bool drainage = false;                // ... and trapped water drained out of the slide
  bool xsph = false;                    // the water drifts with its XSPH-averaged velocity
  std::vector<std::string> describe() const;
};

struct GaugeSpec {
  std::string name;
  double x = 0.0;
  double interval = 0.0;
};

struct ProbeSpec {
  std::string name;
  scene::ProbeKind kind = scene::ProbeKind::Unspecified;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d window_min = Eigen::Vector3d::Zero(), window_max = Eigen::Vector3d::Zero();
  double interval = 0.0;
  // A pressure or velocity sensor's face runs from position to position_end; the probe reads
  // the mean over `points` points spaced evenly along it (1: a point sensor at position).
  Eigen::Vector3d position_end = Eigen::Vector3d::Zero();
  int points = 1;
  // Front probes: +1 when the front is the largest x, −1 when it is the smallest.
  double front_sign = 1.0;
  // SLIDE_FRONT: the thickness that marks the deposit's edge, m; 0 = the outermost particle.
  double min_thickness = 0.0;
};

// What the settling of the initial stress (initial_settling.hpp) did, for the run's log.
struct SettlingSummary {
  double duration = 0.0;        // s of the pre-phase (not part of the run's time)
  std::int64_t steps = 0;
  double residual_speed = 0.0;  // the fastest settling soil particle at its end, m/s
};

template <int D>
struct Config {
  PhysicsPlan plan;
  double dx = 0.0, h = 0.0;
  scene::Kernel kernel = scene::Kernel::CubicSpline;
  double cfl = 0.2;
  sph::Vec<D> gravity = sph::Vec<D>::Zero();
  sph::Vec<D> grid_lo = sph::Vec<D>::Zero(), grid_hi = sph::Vec<D>::Zero();
  sph::Vec<D> domain_lo = sph::Vec<D>::Zero(), domain_hi = sph::Vec<D>::Zero();
  WaterModel water;
  SoilModel soil;
  std::vector<physics::DampingZone> damping;
  double still_water_level = 0.0;
  double end_time = 0.0, output_interval = 0.0, checkpoint_interval = 0.0;
  int threads = 0;
  int sort_interval = 10;
  int shepard_interval = 20;
  std::vector<GaugeSpec> gauges;
  std::vector<ProbeSpec> probes;
  // Guard: a particle faster than this is a blow-up, not physics.
  double speed_limit = 0.0;
  // Seepage coupling (A): the water's side of the drag (its mass, density, viscosity, |g|).
  physics::SeepageCoupling seepage;
  // The tops of the walls along the domain's left and right sides (−∞ where no wall is near a
  // side; +∞, closed, unless set up from a scene): water or soil leaving sideways above them
  // flew over the wall, it did not go through.
  double side_wall_top[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  // Set when slides settled their initial stress before the run (INITIAL_STRESS_SETTLE).
  std::optional<SettlingSummary> settled;
};

template <int D>
struct InitialParticles {
  std::vector<sph::Vec<D>> x, v;
  std::vector<double> rho, p;
  std::vector<std::uint8_t> phase, flags;
  // Scenes with soil only: slide/wall index and the initial stress (packed, stress_tensor.hpp).
  std::vector<std::uint8_t> body;
  std::vector<double> stress;
  std::vector<sph::Vec<D>> wall_normal;
  std::size_t size() const { return x.size(); }
};

}  // namespace landslide::sim

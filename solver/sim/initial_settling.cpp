#include "sim/initial_settling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/stress_tensor.hpp"
#include "scene/particle_layout.hpp"
#include "sim/setup.hpp"
#include "sim/simulation.hpp"

namespace landslide::sim {

namespace {

constexpr auto kSoilPhase = static_cast<std::uint8_t>(scene::Phase::Soil);
constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriods = 3.0;

}  // namespace

std::optional<SettlingSummary> settle_initial_stress(const scene::Scene& s, const Config<2>& c,
                                                     InitialParticles<2>& ip, const SettlingWatch& watch) {
  std::vector<bool> settling(s.slides.size(), false);
  for (std::size_t b = 0; b < s.slides.size(); ++b) settling[b] = scene::settles_initial_stress(s.slides[b]);
  if (std::none_of(settling.begin(), settling.end(), [](bool v) { return v; })) return std::nullopt;

  // The slowest mode: the tallest settling slide of the lowest shear-wave speed.
  std::vector<double> lo(s.slides.size(), std::numeric_limits<double>::infinity());
  std::vector<double> hi(s.slides.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < ip.size(); ++i) {
    if (ip.phase[i] != kSoilPhase || !settling[ip.body[i]]) continue;
    lo[ip.body[i]] = std::min(lo[ip.body[i]], ip.x[i].y());
    hi[ip.body[i]] = std::max(hi[ip.body[i]], ip.x[i].y());
  }
  double omega = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < s.slides.size(); ++b) {
    if (!settling[b] || !(hi[b] >= lo[b])) continue;
    const SoilMaterial& mat = c.soil.materials[b];
    const double height = hi[b] - lo[b] + c.dx;
    const double shear_speed = std::sqrt(std::get<physics::DruckerPrager>(mat.law).elastic.shear / mat.rho0);
    omega = std::min(omega, 0.5 * kPi * shear_speed / height);
  }
  if (!std::isfinite(omega)) return std::nullopt;  // a SETTLE slide with no particles
  Config<2> sc = c;
  for (auto& wall : sc.soil.walls) {
    if (wall.contact == scene::WallContact::Coulomb) wall.contact = scene::WallContact::NoSlip;
  }
  sc.soil.zeta = 0.0;
  sc.plan.soil_stress_diffusion = false;
  sc.plan.soil_consistent_diffusion = false;
  // A zone whose ramp ends left of the grid damps everywhere inside it at the full strength.
  const double gamma = 2.0 * omega;
  sc.damping.push_back({c.grid_lo.x() - 2.0, c.grid_lo.x() - 1.0, gamma});
  sc.plan.damping = true;

  // The settling slides come stress-free from set-up (geostatic_stress leaves them alone).
  InitialParticles<2> start = ip;
  std::fill(start.v.begin(), start.v.end(), sph::Vec<2>::Zero());
  Simulation<2> sim(sc, std::move(start));
  SettlingSummary summary;
  summary.duration = kPeriods * 2.0 * kPi / omega;

  using clock = std::chrono::steady_clock;
  const auto began = clock::now();
  auto last_report = began;
  auto report = [&] {
    Progress p;
    p.settling = true;
    p.time = sim.time();
    p.end_time = summary.duration;
    p.dt = sim.dt();
    p.step = sim.step_count();
    p.fraction = std::min(1.0, sim.time() / summary.duration);
    p.wall_seconds = std::chrono::duration<double>(clock::now() - began).count();
    p.set_rates(p.time, static_cast<double>(p.step), static_cast<double>(sim.size()));
    watch.progress(p);
  };
  while (sim.time() < summary.duration) {
    if (sim.step_count() % 256 == 0) {
      if (watch.should_stop && watch.should_stop()) throw SetupStopped();
      if (watch.progress && std::chrono::duration<double>(clock::now() - last_report).count() >= watch.interval) {
        last_report = clock::now();
        report();
      }
    }
    if (const auto problem = sim.step()) {
      const auto first = static_cast<std::size_t>(std::find(settling.begin(), settling.end(), true) - settling.begin());
      throw std::invalid_argument("slides[" + std::to_string(first) +
                                  "].drucker_prager.initial_stress: the settling before the run (SETTLE) stopped: " +
                                  problem->message());
    }
  }
  summary.steps = sim.step_count();
  if (watch.progress) report();

  const auto& store = sim.particles();
  const std::int32_t* id = store.i32(sph::Field::Id);
  const std::uint8_t* phase = store.u8(sph::Field::Phase);
  const std::uint8_t* body = store.u8(sph::Field::Body);
  const double* stress = store.f64(sph::Field::Stress);
  const sph::Vec<2>* v = store.vec(sph::Field::Velocity);
  constexpr int K = physics::kStressComponents<2>;
  for (std::size_t k = 0; k < store.size(); ++k) {
    if (phase[k] != kSoilPhase || !settling[body[k]]) continue;
    summary.residual_speed = std::max(summary.residual_speed, v[k].norm());
    std::copy_n(stress + K * k, K, &ip.stress[static_cast<std::size_t>(K) * static_cast<std::size_t>(id[k])]);
  }
  return summary;
}

std::string settling_message(const SettlingSummary& summary) {
  char text[160];
  std::snprintf(text, sizeof text,
                "initial stress settled over %.3g s before the run (%lld steps; residual soil speed %.2g m/s)",
                summary.duration, static_cast<long long>(summary.steps), summary.residual_speed);
  return text;
}

}  // namespace landslide::sim

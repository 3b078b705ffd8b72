#include "sim/setup.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/polygon.hpp"
#include "physics/tait_eos.hpp"
#include "scene/estimate.hpp"
#include "scene/particle_layout.hpp"
#include "scene/still_water.hpp"
#include "sph/particle_fields.hpp"

namespace landslide::sim {

std::vector<std::string> PhysicsPlan::describe() const {
  std::vector<std::string> terms;
  if (water) {
    terms.insert(terms.end(), {"water: continuity + density diffusion", "water: Tait EOS",
                               "water: pressure gradient + viscosity", "water-wall: Adami dummy particles + short-range repulsion"});
  }
  if (damping) terms.emplace_back("water: damping zones");
  return terms;
}

std::optional<std::string> unsupported(const scene::Scene& s) {
  if (s.dimension != 2) return "dimension: only 2D scenes run in this version";
  if (!s.slides.empty()) return "slides[0]: slides do not run yet (soil arrives with the Drucker-Prager solver)";
  return std::nullopt;
}

Setup2 setup_2d(const scene::Scene& s) {
  if (auto why = unsupported(s)) throw std::invalid_argument(*why);
  Setup2 out;
  Config<2>& c = out.config;
  const double dx = scene::resolved_dx(s);
  c.dx = dx;
  c.h = s.numerics.smoothing_ratio * dx;
  c.kernel = s.numerics.kernel;
  c.cfl = s.numerics.cfl;
  c.gravity = sph::Vec<2>(s.gravity.x(), s.gravity.y());
  c.domain_lo = sph::Vec<2>(s.domain->min.x(), s.domain->min.y());
  c.domain_hi = sph::Vec<2>(s.domain->max.x(), s.domain->max.y());
  const double pad = (scene::wall_layers(s) + 2) * dx + 2.0 * c.h;
  c.grid_lo = c.domain_lo - sph::Vec<2>::Constant(pad);
  c.grid_hi = c.domain_hi + sph::Vec<2>::Constant(pad);
  c.end_time = s.run.end_time;
  c.output_interval = s.run.output_interval;
  c.checkpoint_interval = s.run.checkpoint_interval;
  c.threads = s.run.threads;
  c.sort_interval = s.numerics.sort_interval;

  WaterModel& w = c.water;
  w.rho0 = s.water.density;
  w.c0 = scene::water_sound_speed(s);
  w.mass = w.rho0 * dx * dx;
  w.laminar = s.water.viscosity.model == scene::ViscosityModel::Laminar;
  w.alpha = s.water.viscosity.alpha;
  w.beta = s.water.viscosity.beta;
  w.nu = s.water.viscosity.kinematic;
  w.diffusion = s.numerics.density_diffusion;
  w.delta = s.numerics.density_diffusion_delta;
  c.plan.water = !s.water.regions.empty();
  for (const auto& z : s.water.damping_zones) c.damping.push_back({z.x_start, z.x_end, z.strength});
  c.plan.damping = !c.damping.empty();
  c.still_water_level = scene::still_water_level(s).value_or(0.0);
  c.speed_limit = 10.0 * std::max(w.c0, 1.0);

  for (const auto& g : s.gauges) {
    c.gauges.push_back({g.name, g.x, g.sampling_interval > 0 ? g.sampling_interval : s.run.sample_interval});
  }
  for (const auto& p : s.probes) {
    ProbeSpec spec{p.name, p.kind, p.position, s.domain->min, s.domain->max,
                   p.sampling_interval > 0 ? p.sampling_interval : s.run.sample_interval};
    if (p.window) {
      spec.window_min = p.window->min;
      spec.window_max = p.window->max;
    }
    c.probes.push_back(spec);
  }

  // Initial particles.
  const physics::TaitEos eos(w.rho0, w.c0 > 0 ? w.c0 : 1.0);
  const double g = s.gravity.norm();
  const auto wave = scene::solitary_profile(s);
  std::vector<double> region_top;
  for (const auto& r : s.water.regions) region_top.push_back(geometry::bounds(scene::region_outline(r)).max.y());
  InitialParticles<2>& ip = out.particles;
  // Exact capacity: push_back's doubling would otherwise hold up to twice the layout in memory.
  const auto counts = scene::count_layout(s, dx, std::numeric_limits<std::int64_t>::max() - 1);
  const auto total = static_cast<std::size_t>(counts.total());
  ip.x.reserve(total);
  ip.v.reserve(total);
  ip.rho.reserve(total);
  ip.p.reserve(total);
  ip.phase.reserve(total);
  ip.flags.reserve(total);
  scene::visit_layout(s, dx, [&](const scene::LayoutPoint& lp) {
    sph::Vec<2> v = sph::Vec<2>::Zero();
    double p = 0.0, rho = w.rho0;
    std::uint8_t flags = 0;
    if (lp.phase == scene::Phase::Water) {
      // Hydrostatic below the region's own surface: a dam-break column stands at its top.
      double surface = s.water.level ? *s.water.level : region_top[static_cast<std::size_t>(lp.body)];
      v = sph::Vec<2>(s.water.initial_velocity.x(), s.water.initial_velocity.y());
      if (wave) {
        surface = c.still_water_level + wave->eta(lp.position.x());
        v.x() += wave->velocity(lp.position.x());
      }
      p = w.rho0 * g * std::max(0.0, surface - lp.position.y());
      rho = eos.density(p);
    } else if (lp.phase == scene::Phase::Wall) {
      if (s.walls[static_cast<std::size_t>(lp.body)].water_no_slip) flags |= sph::kNoSlip;
    }
    ip.x.emplace_back(lp.position.x(), lp.position.y());
    ip.v.push_back(v);
    ip.rho.push_back(rho);
    ip.p.push_back(p);
    ip.phase.push_back(static_cast<std::uint8_t>(lp.phase));
    ip.flags.push_back(flags);
    return true;
  });
  return out;
}

}  // namespace landslide::sim

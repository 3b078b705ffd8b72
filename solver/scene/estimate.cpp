#include "scene/estimate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/polygon.hpp"
#include "scene/defaults.hpp"
#include "scene/particle_layout.hpp"
#include "scene/still_water.hpp"

namespace landslide::scene {
namespace {

double gravity_magnitude(const Scene& s) { return std::max(s.gravity.norm(), 1e-12); }

}  // namespace

// A level set below the water's top must not shrink it: c0 from a vanishing depth lets the
// column collapse at the first step.
double column_height(const Scene& s) {
  const auto bottom = water_bottom(s);
  if (!bottom) return 0.0;
  double top = still_water_level(s).value_or(*bottom);
  for (const Region& r : s.water.regions) {
    const auto outline = region_outline(r);
    if (outline.size() >= 3) top = std::max(top, geometry::bounds(outline).max.y());
  }
  return std::max(0.0, top - *bottom);
}

double expected_max_speed(const Scene& s) {
  if (s.water.max_expected_speed > 0.0) return s.water.max_expected_speed;
  const double g = gravity_magnitude(s);
  const double h = column_height(s);
  // Dam-break front ≈ 2 sqrt(gH) (Ritter); a wave runs at sqrt(gH).
  double u = 2.0 * std::sqrt(g * h);
  if (const auto wave = solitary_profile(s)) u = std::max(u, wave->celerity);
  const double floor_y = s.domain ? s.domain->min.y() : 0.0;
  for (const Slide& sl : s.slides) {
    const auto outline = region_outline(sl.region);
    if (outline.size() < 3) continue;
    const double drop = std::max(0.0, geometry::bounds(outline).max.y() - floor_y);
    // Frictionless free fall over the slide's height above the floor: an upper bound.
    u = std::max(u, sl.initial_velocity.norm() + std::sqrt(2.0 * g * drop));
  }
  return u + s.water.initial_velocity.norm();
}

double water_sound_speed(const Scene& s) {
  if (s.water.regions.empty()) return 0.0;
  if (s.water.sound_speed > 0.0) return s.water.sound_speed;
  const double g = gravity_magnitude(s);
  const double f = defaults::sound_speed_factor;
  return std::max(f * expected_max_speed(s), f * std::sqrt(g * column_height(s)));
}

double bingham_sound_speed(const Scene& s) {
  return s.water.regions.empty() ? defaults::sound_speed_factor * expected_max_speed(s) : water_sound_speed(s);
}

double p_wave_speed(const DruckerPrager& m) {
  const double k = m.youngs_modulus / (3.0 * (1.0 - 2.0 * m.poisson_ratio));
  const double g = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return std::sqrt((k + 4.0 * g / 3.0) / m.density);
}

Estimate estimate_cost(Checker& c, const Scene& s, const Limits& limits, const MemoryModel& mem,
                       const geometry::Poll& poll) {
  Estimate e;
  e.dx = resolved_dx(s);
  if (!(e.dx > 0.0) || !s.domain) return e;
  e.smoothing_length = s.numerics.smoothing_ratio * e.dx;
  const std::string dx_path = s.dx ? "resolution.dx" : "resolution.particles_across_slide";
  // Cheap bounds first, so that a hostile scene cannot make validation itself expensive:
  // the particle count from areas, and the work of the lattice walk (lattice points visited
  // times the edges each test looks at).
  const double cell = e.dx * e.dx;
  const double thickness = wall_layers(s) * e.dx;
  auto lattice_points = [&](const std::vector<geometry::Point>& pts, double pad) {
    const auto b = geometry::bounds(pts);
    return (b.max.x() - b.min.x() + 2 * pad + e.dx) * (b.max.y() - b.min.y() + 2 * pad + e.dx) / cell;
  };
  double wall_edges = 0.0, slide_edges = 0.0, area = 0.0, work = 0.0;
  for (const Wall& w : s.walls) {
    std::vector<geometry::Point> pts;
    if (const auto* pl = std::get_if<Polyline>(&w.shape)) {
      for (const Vec3& p : pl->points) pts.emplace_back(p.x(), p.y());
      wall_edges += static_cast<double>(pts.size());
    } else if (const auto* b = std::get_if<Box>(&w.shape)) {
      pts = {{b->min.x(), b->min.y()}, {b->max.x(), b->max.y()}};
      wall_edges += 4.0;
    }
    if (!pts.empty()) work += lattice_points(pts, thickness) * static_cast<double>(pts.size());
  }
  for (const Slide& sl : s.slides) slide_edges += static_cast<double>(region_outline(sl.region).size());
  auto add_region = [&](const Region& r, double extra_edges) {
    const auto outline = region_outline(r);
    if (outline.size() < 3) return;
    area += region_area(r);
    work += lattice_points(outline, 0.0) * (static_cast<double>(outline.size()) + wall_edges + extra_edges);
  };
  for (const Slide& sl : s.slides) add_region(sl.region, slide_edges);
  for (const Region& r : s.water.regions) add_region(r, slide_edges + 4.0 * static_cast<double>(s.water.regions.size()));
  const double bound = area / cell;
  const double cap = static_cast<double>(limits.max_particles);
  if (bound > 2.0 * cap) {
    e.total_particles = static_cast<std::int64_t>(std::min(bound, 9e18));
    c.error(dx_path, "about " + format_number(bound) + " particles at dx = " + format_number(e.dx) +
                         " m, over the limit of " + std::to_string(limits.max_particles) + "; use a larger dx");
    return e;
  }
  if (work > 64.0 * std::max(cap, 1e6)) {
    c.error(dx_path, "the geometry is too detailed for dx = " + format_number(e.dx) +
                         " m (about " + format_number(work) + " point-in-shape tests); simplify it or use a larger dx");
    return e;
  }

  // Lattice indices are 32-bit (particle_layout.cpp packs two in a key), counted from the
  // domain's corner, and the solver's neighbour grid has a cell per (2h)² of the domain: a
  // domain far larger than its particles would overflow the one and exhaust memory with the other.
  const double nx = (s.domain->max.x() - s.domain->min.x()) / e.dx, ny = (s.domain->max.y() - s.domain->min.y()) / e.dx;
  const double max_sites = 16.0 * std::max(static_cast<double>(limits.max_particles), 1e6);
  if (!(nx <= 1e9 && ny <= 1e9 && nx * ny <= max_sites)) {
    c.error("domain.box", "spans " + format_number(nx) + " x " + format_number(ny) + " steps of dx = " +
                              format_number(e.dx) + " m (limit 1e9 per axis, " + format_number(max_sites) +
                              " in all); use a smaller domain or a larger dx");
    return e;
  }

  std::map<std::pair<int, int>, std::int64_t> per_body;
  std::int64_t seen = 0;
  const bool complete = visit_layout(s, e.dx, [&](const LayoutPoint& p) {
    ++per_body[{static_cast<int>(p.phase), p.body}];
    switch (p.phase) {
      case Phase::Water: ++e.water_particles; break;
      case Phase::Soil: ++e.soil_particles; break;
      case Phase::Rigid: ++e.rigid_particles; break;
      case Phase::Wall: ++e.wall_particles; break;
      case Phase::Lost: break;
    }
    return ++seen <= limits.max_particles;
  }, poll);
  e.total_particles = e.water_particles + e.soil_particles + e.rigid_particles + e.wall_particles;
  if (!complete) {
    c.error(dx_path, "more than " + std::to_string(limits.max_particles) + " particles at dx = " +
                         format_number(e.dx) + " m (the limit); use a larger dx");
    return e;
  }
  for (std::size_t i = 0; i < s.slides.size(); ++i) {
    const int phase = static_cast<int>(std::holds_alternative<RigidBody>(s.slides[i].material) ? Phase::Rigid : Phase::Soil);
    if (per_body[{phase, static_cast<int>(i)}] == 0) {
      c.error(index_path("slides", i) + ".region", "holds no particle at dx = " + format_number(e.dx) +
                                                       " m (too small, or inside a wall)");
    }
  }
  for (std::size_t i = 0; i < s.water.regions.size(); ++i) {
    if (per_body[{static_cast<int>(Phase::Water), static_cast<int>(i)}] == 0) {
      c.error(index_path("water.regions", i), "holds no water particle at dx = " + format_number(e.dx) +
                                                  " m (too small, or covered by walls or slides)");
    }
  }

  // Time-step limits of the active materials only (docs/physics.md §1.6).
  const double h = e.smoothing_length;
  const double u = expected_max_speed(s);
  const double cfl = s.numerics.cfl;
  auto consider = [&](double dt, const char* name) {
    if (dt > 0.0 && std::isfinite(dt) && (e.time_step == 0.0 || dt < e.time_step)) {
      e.time_step = dt;
      e.time_step_limit = name;
    }
  };
  consider(0.25 * std::sqrt(h / gravity_magnitude(s)), "gravity force");
  if (!s.water.regions.empty()) {
    e.sound_speed = water_sound_speed(s);
    consider(cfl * h / (e.sound_speed + u), "water CFL");
    if (s.water.viscosity.model == ViscosityModel::Laminar) {
      consider(0.125 * h * h / s.water.viscosity.kinematic, "water viscosity");
    }
  }
  for (const Slide& sl : s.slides) {
    if (const auto* dp = std::get_if<DruckerPrager>(&sl.material)) {
      e.soil_sound_speed = std::max(e.soil_sound_speed, p_wave_speed(*dp));
    } else if (const auto* b = std::get_if<Bingham>(&sl.material)) {
      // The regularised viscosity peaks at μ_B + τ_y m for vanishing shear rate.
      const double mu = b->plastic_viscosity + b->yield_stress * b->regularisation;
      consider(0.125 * h * h * b->density / mu, "Bingham viscosity");
      consider(cfl * h / (bingham_sound_speed(s) + u), "Bingham CFL");
    }
  }
  if (e.soil_sound_speed > 0.0) consider(cfl * h / (e.soil_sound_speed + u), "soil CFL");

  if (e.time_step > 0.0 && std::isfinite(s.run.end_time) && s.run.end_time > 0.0) {
    const double steps = std::ceil(s.run.end_time / e.time_step);
    e.steps = static_cast<std::int64_t>(std::min(steps, 9e18));
    if (steps > static_cast<double>(limits.max_steps)) {
      c.error("run.end_time", "needs about " + format_number(steps) + " time steps (limit " +
                                  std::to_string(limits.max_steps) + ")");
    }
  }
  // With soil in the scene every particle carries the soil group's fields.
  const std::int64_t soil_extra = e.soil_particles > 0 ? mem.soil - mem.water : 0;
  e.memory_bytes = e.water_particles * mem.water + e.soil_particles * mem.soil + e.rigid_particles * mem.rigid +
                   e.wall_particles * mem.wall + (e.water_particles + e.rigid_particles + e.wall_particles) * soil_extra;
  if (s.numerics.xsph_epsilon > 0.0 && e.water_particles > 0) e.memory_bytes += e.total_particles * mem.xsph;
  if (s.numerics.interface_separation > 0.0 && s.numerics.coupling != Coupling::Seepage && e.water_particles > 0 &&
      e.soil_particles > 0) {
    e.memory_bytes += e.total_particles * mem.separation;
  }
  if (s.numerics.stress_regularisation == StressRegularisation::ConsistentDiffusion && s.numerics.stress_diffusion_zeta > 0.0 &&
      e.soil_particles > 0) {
    e.memory_bytes += e.total_particles * mem.stress_gradient;
  }
  if (e.total_particles == 0) c.error(dx_path, "the scene generates no particle at this spacing");
  return e;
}

}  // namespace landslide::scene

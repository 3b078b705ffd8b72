#include "sim/setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "geometry/polygon.hpp"
#include "physics/tait_eos.hpp"
#include "scene/estimate.hpp"
#include "scene/particle_layout.hpp"
#include "scene/still_water.hpp"
#include "sim/initial_settling.hpp"
#include "sph/particle_fields.hpp"

namespace landslide::sim {

std::vector<std::string> PhysicsPlan::describe() const {
  std::vector<std::string> terms;
  if (water) {
    terms.insert(terms.end(), {"water: continuity + density diffusion", "water: Tait EOS",
                               "water: pressure gradient + viscosity", "water-wall: Adami dummy particles + short-range repulsion"});
  }
  if (damping) terms.emplace_back("water: damping zones");
  if (xsph) terms.emplace_back("water: XSPH drift (positions move with the neighbours' mean velocity)");
  if (soil) {
    terms.insert(terms.end(), {"soil: continuity + stress divergence + artificial viscosity",
                               "soil: Drucker-Prager (Jaumann rate, non-associated flow, tension cracking, radial return)",
                               "soil-wall: extrapolated stress, no-slip / free-slip / Coulomb friction"});
  }
  if (soil_consistent_diffusion) {
    terms.emplace_back("soil: stress diffusion corrected by renormalised stress gradients (consistent)");
  } else if (soil_stress_diffusion) {
    terms.emplace_back("soil: stress diffusion with geostatic correction");
  }
  if (soil_shepard) terms.emplace_back("soil: Shepard re-interpolation of the stress every N steps");
  if (soil_artificial_stress) terms.emplace_back("soil: Monaghan-Gray artificial stress");
  if (soil_density_floor) terms.emplace_back("soil: density floored at a fraction of the slide's density (numerical guard)");
  if (bingham) terms.emplace_back("slide: regularised Bingham fluid (Papanastasiou), Tait pressure, total stress");
  if (rigid && !rigid_free) terms.emplace_back("slide: rigid body in prescribed motion (keyframes), a moving boundary for the water");
  if (rigid_free) {
    terms.emplace_back("slide: rigid body sliding freely (translation; gravity, water reaction, unilateral wall contact, Coulomb basal friction)");
  }
  if (soil_water && !seepage) {
    terms.emplace_back("soil-water: interface coupling (B), soil as a moving Adami wall, symmetric pressure + viscous pair forces");
  }
  if (separation) terms.emplace_back("soil-water: unlike-pair separation, gated by each particle's share of the other phase");
  if (drainage) terms.emplace_back("soil-water: drainage of trapped water (a water particle more than dx inside trades places with the soil above it)");
  if (seepage) {
    terms.emplace_back("soil-water: seepage coupling (A), interpenetrating phases, porosity-weighted pressure, Darcy/Ergun drag (relaxed)");
  }
  return terms;
}

std::optional<std::string> unsupported(const scene::Scene& s) {
  if (s.dimension != 2) return "dimension: only 2D scenes run in this version";
  bool soil = false;
  std::optional<std::size_t> rigid;
  for (std::size_t i = 0; i < s.slides.size(); ++i) {
    const std::string path = "slides[" + std::to_string(i) + "]";
    soil = true;
    if (std::holds_alternative<scene::RigidBody>(s.slides[i].material)) {
      rigid = i;
      continue;
    }
    if (std::holds_alternative<scene::Bingham>(s.slides[i].material)) continue;
    const auto* dp = std::get_if<scene::DruckerPrager>(&s.slides[i].material);
    if (!dp) return path + ": give drucker_prager, bingham or rigid";
  }
  if (rigid && s.slides.size() > 1) {
    // A rigid body meets only water and walls: soil or another body would pass through it.
    return "slides[" + std::to_string(*rigid) + "].rigid: a rigid slide must be the scene's only slide in this version";
  }
  if (soil && !s.water.regions.empty()) {
    if (s.numerics.coupling == scene::Coupling::Hybrid) {
      return "numerics.coupling: HYBRID is not implemented; use INTERFACE or SEEPAGE";
    }
    if (s.numerics.coupling == scene::Coupling::Seepage) {
      for (std::size_t i = 0; i < s.slides.size(); ++i) {
        if (!std::holds_alternative<scene::DruckerPrager>(s.slides[i].material)) {
          return "slides[" + std::to_string(i) +
                 "]: the seepage coupling takes Drucker-Prager slides only (a Bingham or rigid slide is impermeable: use INTERFACE)";
        }
      }
    }
  }
  return std::nullopt;
}

namespace {

// Artificial stress: on when asked, else when any slide is cohesive (docs/physics.md §1.3).
bool wants_artificial_stress(const scene::Scene& s) {
  return s.numerics.artificial_stress.value_or(scene::has_cohesive_slide(s));
}

SoilModel soil_model(const scene::Scene& s, double dx) {
  SoilModel m;
  m.alpha = s.numerics.soil_artificial_viscosity;
  const bool diffusion = s.numerics.stress_regularisation == scene::StressRegularisation::Diffusion ||
                         s.numerics.stress_regularisation == scene::StressRegularisation::ConsistentDiffusion;
  m.zeta = diffusion ? s.numerics.stress_diffusion_zeta : 0.0;
  for (const auto& slide : s.slides) {
    SoilMaterial mat;
    if (const auto* dp = std::get_if<scene::DruckerPrager>(&slide.material)) {
      const auto form = dp->plastic_potential == scene::PlasticPotential::Bui2008 ? physics::DilatancyForm::Bui2008
                                                                                  : physics::DilatancyForm::AlphaPsi;
      mat.law = physics::DruckerPrager::make(dp->youngs_modulus, dp->poisson_ratio, dp->friction, dp->cohesion,
                                             dp->dilatancy, form);
      mat.rho0 = dp->density;
      mat.mass = dp->density * dx * dx;
      mat.k0 = 1.0 - std::sin(dp->friction);
      mat.density_floor = physics::SoilDensityFloor::of(s.numerics.soil_density_floor, dp->density);
      mat.seepage = {dp->porosity, dp->density, dp->permeability, dp->grain_diameter};
    } else if (const auto* b = std::get_if<scene::Bingham>(&slide.material)) {
      const physics::TaitEos eos(b->density, scene::bingham_sound_speed(s));
      mat.law = physics::BinghamFluid{b->yield_stress, b->plastic_viscosity, b->regularisation, eos};
      mat.rho0 = b->density;
      mat.mass = b->density * dx * dx;
      mat.k0 = 1.0;  // a fluid at rest: isotropic stress
    } else if (const auto* rb = std::get_if<scene::RigidBody>(&slide.material)) {
      physics::RigidSlide body;
      if (const auto* f = std::get_if<scene::RigidBody::FreeSliding>(&rb->motion)) {
        body.free_sliding = true;
        if (f->basal_friction) body.basal_mu = std::tan(*f->basal_friction);
      } else {
        for (const auto& k : std::get<scene::RigidBody::Prescribed>(rb->motion).keyframes) {
          body.motion.t.push_back(k.t);
          body.motion.v.push_back(k.velocity);
        }
      }
      mat.law = std::move(body);
      mat.rho0 = rb->density;
      mat.mass = rb->density * dx * dx;
    }
    // The time step's limits, from the law's contract.
    std::visit(
        [&](const auto& law) {
          mat.c_p = law.signal_speed(mat.rho0);
          m.nu_max = std::max(m.nu_max, law.max_kinematic_viscosity(mat.rho0));
        },
        mat.law);
    m.c_max = std::max(m.c_max, mat.c_p);
    m.materials.push_back(mat);
  }
  for (const auto& w : s.walls) m.walls.push_back({w.contact, std::tan(w.friction)});
  m.artificial_stress_epsilon = s.numerics.artificial_stress_epsilon;
  m.artificial_stress_exponent = s.numerics.artificial_stress_exponent;
  return m;
}

// Geostatic K0 stress (docs/physics.md §1.3): σ_yy = ρ g (y − y_top), σ_xx = σ_zz = K0 σ_yy, with
// y_top the top of the slide's own particle column (the lattice keeps columns exact). With
// water in the scene the stress is effective and the unit weight below the still-water level
// d is the buoyant one: σ_yy = −g [ρ (y_top − y) − ρ_w (min(y_top, d) − y)⁺] (under the seepage
// coupling (1 − n) ρ_w, the slide's ρ being its skeleton's). A Bingham
// fluid starts at rest under its total hydrostatic pressure instead.
void geostatic_stress(const scene::Scene& s, const Config<2>& c, InitialParticles<2>& ip) {
  std::map<std::pair<int, long long>, double> top;  // (slide, column) → highest particle y
  auto column = [&](double x) { return std::llround(x / c.dx); };
  for (std::size_t i = 0; i < ip.size(); ++i) {
    if (ip.phase[i] != static_cast<std::uint8_t>(scene::Phase::Soil)) continue;
    auto [it, fresh] = top.try_emplace({ip.body[i], column(ip.x[i].x())}, ip.x[i].y());
    if (!fresh) it->second = std::max(it->second, ip.x[i].y());
  }
  const double g = s.gravity.norm();
  for (std::size_t i = 0; i < ip.size(); ++i) {
    if (ip.phase[i] != static_cast<std::uint8_t>(scene::Phase::Soil)) continue;
    const SoilMaterial& mat = c.soil.materials[ip.body[i]];
    if (mat.rigid()) continue;  // no stress
    const double y_top = top.at({ip.body[i], column(ip.x[i].x())}) + 0.5 * c.dx;
    const double y = ip.x[i].y();
    double* st = &ip.stress[4 * i];
    if (const auto* fluid = std::get_if<physics::BinghamFluid>(&mat.law)) {
      // Total stress: the fluid's own weight and the water above its column, with the density
      // that its equation of state gives that pressure.
      const double water_above = c.plan.soil_water ? std::max(0.0, c.still_water_level - y_top) : 0.0;
      const double p = g * (mat.rho0 * (y_top - y) + c.water.rho0 * water_above);
      st[0] = st[1] = st[3] = -p;
      st[2] = 0.0;
      ip.rho[i] = fluid->eos.density(p);
      continue;
    }
    const auto* dp = std::get_if<scene::DruckerPrager>(&s.slides[ip.body[i]].material);
    // SETTLE slides stay stress-free: gravity is turned on over them (initial_settling.hpp), as
    // K0 would be kept wherever it is already balanced (a confined level layer).
    if (!dp || dp->initial_stress != scene::InitialStress::GeostaticK0) continue;
    const double submerged = c.plan.soil_water ? std::max(0.0, std::min(y_top, c.still_water_level) - y) : 0.0;
    // Buoyancy takes ρ_w from a saturated slide's weight (interface) and (1 − n) ρ_w from a
    // skeleton whose pore water is carried apart (seepage).
    const double lift = c.water.rho0 * (c.plan.seepage ? 1.0 - mat.seepage.porosity0 : 1.0);
    const double syy = -g * (mat.rho0 * (y_top - y) - lift * submerged);
    st[0] = mat.k0 * syy;
    st[1] = syy;
    st[2] = 0.0;
    st[3] = mat.k0 * syy;
    // Start on or inside the yield surface.
    physics::Tensor3 t = physics::unpack_stress<2>(st);
    std::get<physics::DruckerPrager>(mat.law).return_map(t);
    physics::pack_stress<2>(t, st);
  }
}

// The highest wall point within `reach` of the domain's left and right sides.
void side_wall_tops(const scene::Scene& s, double reach, Config<2>& c) {
  c.side_wall_top[0] = c.side_wall_top[1] = -std::numeric_limits<double>::infinity();
  auto consider = [&](const scene::Vec3& p) {
    if (p.x() <= c.domain_lo.x() + reach) c.side_wall_top[0] = std::max(c.side_wall_top[0], p.y());
    if (p.x() >= c.domain_hi.x() - reach) c.side_wall_top[1] = std::max(c.side_wall_top[1], p.y());
  };
  for (const auto& wall : s.walls) {
    if (const auto* line = std::get_if<scene::Polyline>(&wall.shape)) {
      for (const auto& p : line->points) consider(p);
    } else if (const auto* box = std::get_if<scene::Box>(&wall.shape)) {
      consider(box->min);
      consider(scene::Vec3(box->min.x(), box->max.y(), 0.0));
      consider(scene::Vec3(box->max.x(), box->min.y(), 0.0));
      consider(box->max);
    }
  }
}

}  // namespace

Setup2 setup_2d(const scene::Scene& s, int threads, bool settle, const SettlingWatch& watch) {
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
  c.threads = threads > 0 ? threads : s.run.threads;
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
  w.xsph_epsilon = s.numerics.xsph_epsilon;
  w.interface_separation = s.numerics.interface_separation;
  c.plan.water = !s.water.regions.empty();
  c.plan.xsph = c.plan.water && w.xsph_epsilon > 0.0;
  c.plan.soil = !s.slides.empty();
  c.plan.soil_water = c.plan.water && c.plan.soil;
  c.plan.seepage = c.plan.soil_water && s.numerics.coupling == scene::Coupling::Seepage;
  c.plan.separation = c.plan.soil_water && !c.plan.seepage && w.interface_separation > 0.0;
  c.plan.drainage = c.plan.separation && s.numerics.interface_drainage;
  // Ergun's viscosity: the laminar model's, else water's at 20 °C.
  c.seepage = {w.mass, w.rho0, w.laminar && w.nu > 0.0 ? w.rho0 * w.nu : 1.0e-3, s.gravity.norm()};
  if (c.plan.soil) {
    c.soil = soil_model(s, dx);
    c.plan.soil_stress_diffusion = c.soil.zeta > 0.0;
    c.plan.soil_consistent_diffusion =
        c.plan.soil_stress_diffusion && s.numerics.stress_regularisation == scene::StressRegularisation::ConsistentDiffusion;
    c.plan.soil_artificial_stress = wants_artificial_stress(s);
    c.plan.soil_density_floor = std::any_of(c.soil.materials.begin(), c.soil.materials.end(),
                                            [](const SoilMaterial& m) { return m.density_floor.floor > 0.0; });
    c.plan.soil_shepard = s.numerics.stress_regularisation == scene::StressRegularisation::Shepard;
    c.shepard_interval = s.numerics.shepard_interval;
    c.plan.bingham = std::any_of(c.soil.materials.begin(), c.soil.materials.end(),
                                 [](const SoilMaterial& m) { return std::holds_alternative<physics::BinghamFluid>(m.law); });
    c.plan.rigid = std::any_of(c.soil.materials.begin(), c.soil.materials.end(),
                               [](const SoilMaterial& m) { return m.rigid() != nullptr; });
    c.plan.rigid_free = std::any_of(c.soil.materials.begin(), c.soil.materials.end(),
                                    [](const SoilMaterial& m) { return m.rigid() && m.rigid()->free_sliding; });
  }
  for (const auto& z : s.water.damping_zones) c.damping.push_back({z.x_start, z.x_end, z.strength});
  c.plan.damping = !c.damping.empty();
  c.still_water_level = scene::still_water_level(s).value_or(0.0);
  c.speed_limit = 10.0 * std::max({c.plan.water ? w.c0 : 0.0, c.soil.c_max, 1.0});
  side_wall_tops(s, pad, c);

  for (const auto& g : s.gauges) {
    c.gauges.push_back({g.name, g.x, g.sampling_interval > 0 ? g.sampling_interval : s.run.sample_interval});
  }
  for (const auto& p : s.probes) {
    ProbeSpec spec{p.name, p.kind, p.position, s.domain->min, s.domain->max,
                   p.sampling_interval > 0 ? p.sampling_interval : s.run.sample_interval};
    spec.position_end = p.position_end.value_or(p.position);
    if (p.position_end) {
      // At most Δx/2 apart, so that the face's mean does not depend on where the points fall
      // between particles.
      const double length = (*p.position_end - p.position).norm();
      spec.points = std::max(2, static_cast<int>(std::ceil(length / (0.5 * dx))) + 1);
    }
    if (p.window) {
      spec.window_min = p.window->min;
      spec.window_max = p.window->max;
    }
    if (p.front_direction == scene::FrontDirection::NegativeX) spec.front_sign = -1.0;
    spec.min_thickness = p.min_thickness;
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
  if (c.plan.soil) {
    ip.body.reserve(total);
    ip.stress.reserve(4 * total);
    ip.wall_normal.reserve(total);
  }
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
    } else if (lp.phase == scene::Phase::Soil || lp.phase == scene::Phase::Rigid) {
      const auto& slide = s.slides[static_cast<std::size_t>(lp.body)];
      const SoilMaterial& mat = c.soil.materials[static_cast<std::size_t>(lp.body)];
      rho = mat.rho0;
      // A prescribed body starts at its first keyframe's velocity, not at initial_velocity.
      const physics::RigidSlide* rigid = mat.rigid();
      const scene::Vec3 v0 =
          rigid && !rigid->free_sliding ? scene::Vec3(rigid->motion.velocity(0.0)) : slide.initial_velocity;
      v = sph::Vec<2>(v0.x(), v0.y());
    }
    if (c.plan.soil) {
      ip.body.push_back(static_cast<std::uint8_t>(lp.body));
      ip.stress.insert(ip.stress.end(), 4, 0.0);
      ip.wall_normal.emplace_back(lp.normal.x(), lp.normal.y());
    }
    ip.x.emplace_back(lp.position.x(), lp.position.y());
    ip.v.push_back(v);
    ip.rho.push_back(rho);
    ip.p.push_back(p);
    // A rigid body runs as a stress-free soil body whose material says rigid (the soil pass
    // moves it, the coupling makes it a moving wall for the water): phase soil.
    ip.phase.push_back(static_cast<std::uint8_t>(lp.phase == scene::Phase::Rigid ? scene::Phase::Soil : lp.phase));
    ip.flags.push_back(flags);
    return true;
  });
  if (c.plan.soil) {
    geostatic_stress(s, c, ip);
    if (settle) c.settled = settle_initial_stress(s, c, ip, watch);
  }
  return out;
}

}  // namespace landslide::sim

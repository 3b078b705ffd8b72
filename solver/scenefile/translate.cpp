#include "scenefile/translate.hpp"

#include <algorithm>
#include <numbers>
#include <variant>

#include "scene/defaults.hpp"

namespace landslide::scenefile {
namespace {

namespace d = scene::defaults;
constexpr double kRad = std::numbers::pi / 180.0;

scene::Vec3 vec(const v1::Vector& v) { return {v.x(), v.y(), v.z()}; }

scene::Box box(const v1::Box& b) { return {vec(b.min()), vec(b.max())}; }

scene::Polygon polygon(const v1::Polygon& p) {
  scene::Polygon out;
  for (const auto& v : p.vertices()) out.vertices.push_back(vec(v));
  return out;
}

scene::Region region(const v1::Region& r) {
  switch (r.shape_case()) {
    case v1::Region::kPolygon: return polygon(r.polygon());
    case v1::Region::kBox: return box(r.box());
    default: return std::monostate{};
  }
}

scene::Wall wall(const v1::Wall& w, double terrain_friction) {
  scene::Wall out;
  out.name = w.name();
  if (w.has_polyline()) {
    scene::Polyline pl;
    for (const auto& p : w.polyline().points()) pl.points.push_back(vec(p));
    out.shape = pl;
  } else if (w.has_box()) {
    out.shape = box(w.box());
  }
  switch (w.contact()) {
    case v1::WALL_CONTACT_NO_SLIP: out.contact = scene::WallContact::NoSlip; break;
    case v1::WALL_CONTACT_FREE_SLIP: out.contact = scene::WallContact::FreeSlip; break;
    default: out.contact = scene::WallContact::Coulomb; break;
  }
  out.friction = w.has_friction_deg() ? w.friction_deg() * kRad : terrain_friction;
  out.adhesion = w.adhesion();
  out.water_no_slip = w.water_no_slip();
  return out;
}

scene::Water water(const v1::Water& w) {
  scene::Water out;
  for (const auto& r : w.regions()) out.regions.push_back(region(r));
  if (w.has_level()) out.level = w.level();
  out.density = w.has_density() ? w.density() : d::water_density;
  const auto& v = w.viscosity();
  out.viscosity.model = v.model() == v1::VISCOSITY_MODEL_LAMINAR ? scene::ViscosityModel::Laminar
                                                                  : scene::ViscosityModel::Artificial;
  out.viscosity.alpha = v.has_alpha() ? v.alpha() : d::water_alpha;
  out.viscosity.beta = v.beta();
  out.viscosity.kinematic = v.has_kinematic() ? v.kinematic() : d::water_kinematic_viscosity;
  out.sound_speed = w.sound_speed();
  out.max_expected_speed = w.max_expected_speed();
  for (const auto& z : w.damping_zones()) {
    out.damping_zones.push_back({z.x_start(), z.x_end(), z.has_strength() ? z.strength() : d::damping_strength});
  }
  out.initial_velocity = vec(w.initial_velocity());
  if (w.has_solitary_wave()) out.solitary_wave = scene::SolitaryWave{w.solitary_wave().amplitude(), w.solitary_wave().crest_x()};
  return out;
}

scene::DruckerPrager drucker_prager(const v1::DruckerPrager& m) {
  scene::DruckerPrager out;
  out.density = m.density();
  out.youngs_modulus = m.youngs_modulus();
  out.poisson_ratio = m.poisson_ratio();
  out.friction = m.friction_deg() * kRad;
  out.cohesion = m.cohesion();
  out.dilatancy = m.dilatancy_deg() * kRad;
  out.plastic_potential = m.plastic_potential() == v1::PLASTIC_POTENTIAL_BUI2008 ? scene::PlasticPotential::Bui2008
                                                                                 : scene::PlasticPotential::AlphaPsi;
  out.porosity = m.porosity();
  out.permeability = m.permeability();
  out.grain_diameter = m.grain_diameter();
  switch (m.initial_stress()) {
    case v1::INITIAL_STRESS_SETTLE: out.initial_stress = scene::InitialStress::Settle; break;
    case v1::INITIAL_STRESS_NONE: out.initial_stress = scene::InitialStress::None; break;
    default: out.initial_stress = scene::InitialStress::GeostaticK0; break;
  }
  return out;
}

scene::RigidBody rigid(const v1::RigidBody& m) {
  scene::RigidBody out;
  out.density = m.density();
  if (m.has_free_sliding()) {
    scene::RigidBody::FreeSliding f;
    if (m.free_sliding().has_basal_friction_deg()) f.basal_friction = m.free_sliding().basal_friction_deg() * kRad;
    out.motion = f;
  } else if (m.has_prescribed()) {
    scene::RigidBody::Prescribed p;
    for (const auto& k : m.prescribed().keyframes()) p.keyframes.push_back({k.t(), vec(k.velocity())});
    out.motion = p;
  }
  return out;
}

scene::Slide slide(const v1::Slide& s) {
  scene::Slide out;
  out.name = s.name();
  out.region = region(s.region());
  switch (s.material_case()) {
    case v1::Slide::kDruckerPrager: out.material = drucker_prager(s.drucker_prager()); break;
    case v1::Slide::kRigid: out.material = rigid(s.rigid()); break;
    case v1::Slide::kBingham: {
      const auto& b = s.bingham();
      out.material = scene::Bingham{b.density(), b.yield_stress(), b.plastic_viscosity(),
                                    b.has_regularisation() ? b.regularisation() : d::bingham_regularisation};
      break;
    }
    default: break;
  }
  out.initial_velocity = vec(s.initial_velocity());
  return out;
}

scene::ProbeKind probe_kind(v1::ProbeKind k) {
  switch (k) {
    case v1::PROBE_KIND_PRESSURE: return scene::ProbeKind::Pressure;
    case v1::PROBE_KIND_VELOCITY: return scene::ProbeKind::Velocity;
    case v1::PROBE_KIND_SURGE_FRONT: return scene::ProbeKind::SurgeFront;
    case v1::PROBE_KIND_SLIDE_FRONT: return scene::ProbeKind::SlideFront;
    case v1::PROBE_KIND_DEPOSIT_HEIGHT: return scene::ProbeKind::DepositHeight;
    case v1::PROBE_KIND_ENERGY: return scene::ProbeKind::Energy;
    case v1::PROBE_KIND_SOIL_KINETIC_ENERGY: return scene::ProbeKind::SoilKineticEnergy;
    case v1::PROBE_KIND_WATER_IN_SLIDE: return scene::ProbeKind::WaterInSlide;
    default: return scene::ProbeKind::Unspecified;
  }
}

scene::FrontDirection front_direction(v1::FrontDirection d) {
  switch (d) {
    case v1::FRONT_DIRECTION_UNSPECIFIED: return scene::FrontDirection::Unset;
    case v1::FRONT_DIRECTION_POSITIVE_X: return scene::FrontDirection::PositiveX;
    case v1::FRONT_DIRECTION_NEGATIVE_X: return scene::FrontDirection::NegativeX;
    default: return scene::FrontDirection::Invalid;
  }
}

scene::Numerics numerics(const v1::Numerics& n) {
  scene::Numerics out;
  out.kernel = n.kernel() == v1::KERNEL_WENDLAND_C2 ? scene::Kernel::WendlandC2 : scene::Kernel::CubicSpline;
  out.smoothing_ratio = n.has_smoothing_ratio() ? n.smoothing_ratio() : d::smoothing_ratio_for(out.kernel);
  out.cfl = n.has_cfl() ? n.cfl() : d::cfl;
  switch (n.density_diffusion()) {
    case v1::DENSITY_DIFFUSION_NONE: out.density_diffusion = scene::DensityDiffusion::None; break;
    case v1::DENSITY_DIFFUSION_MOLTENI_COLAGROSSI: out.density_diffusion = scene::DensityDiffusion::MolteniColagrossi; break;
    default: out.density_diffusion = scene::DensityDiffusion::Fourtakas; break;
  }
  out.density_diffusion_delta = n.has_density_diffusion_delta() ? n.density_diffusion_delta() : d::density_diffusion_delta;
  out.integrator = n.integrator() == v1::INTEGRATOR_PREDICTOR_CORRECTOR ? scene::Integrator::PredictorCorrector
                                                                         : scene::Integrator::KickDriftKick;
  out.soil_artificial_viscosity = n.has_soil_artificial_viscosity() ? n.soil_artificial_viscosity()
                                                                    : d::soil_artificial_viscosity;
  switch (n.stress_regularisation()) {
    case v1::STRESS_REGULARISATION_NONE: out.stress_regularisation = scene::StressRegularisation::None; break;
    case v1::STRESS_REGULARISATION_SHEPARD: out.stress_regularisation = scene::StressRegularisation::Shepard; break;
    case v1::STRESS_REGULARISATION_CONSISTENT_DIFFUSION:
      out.stress_regularisation = scene::StressRegularisation::ConsistentDiffusion;
      break;
    default: out.stress_regularisation = scene::StressRegularisation::Diffusion; break;
  }
  out.stress_diffusion_zeta = n.has_stress_diffusion_zeta() ? n.stress_diffusion_zeta() : d::stress_diffusion_zeta;
  if (n.has_artificial_stress()) out.artificial_stress = n.artificial_stress();
  out.artificial_stress_epsilon = n.has_artificial_stress_epsilon() ? n.artificial_stress_epsilon()
                                                                    : d::artificial_stress_epsilon;
  out.artificial_stress_exponent = n.has_artificial_stress_exponent() ? n.artificial_stress_exponent()
                                                                      : d::artificial_stress_exponent;
  if (n.has_xsph_epsilon()) out.xsph_epsilon = n.xsph_epsilon();
  if (n.has_interface_separation()) out.interface_separation = n.interface_separation();
  if (n.has_interface_drainage()) out.interface_drainage = n.interface_drainage();
  out.soil_density_floor = n.has_soil_density_floor() ? n.soil_density_floor() : d::soil_density_floor;
  switch (n.coupling()) {
    case v1::COUPLING_SEEPAGE: out.coupling = scene::Coupling::Seepage; break;
    case v1::COUPLING_HYBRID: out.coupling = scene::Coupling::Hybrid; break;
    default: out.coupling = scene::Coupling::Interface; break;
  }
  out.wall_layers = n.wall_layers();
  out.sort_interval = n.sort_interval() != 0 ? n.sort_interval() : d::sort_interval;
  out.shepard_interval = n.shepard_interval() != 0 ? n.shepard_interval() : d::shepard_interval;
  return out;
}

bool water_meets_soil_at_an_interface(const scene::Scene& s) {
  const bool soil = std::any_of(s.slides.begin(), s.slides.end(), [](const scene::Slide& sl) {
    return std::holds_alternative<scene::DruckerPrager>(sl.material);
  });
  return soil && !s.water.regions.empty() && s.numerics.coupling == scene::Coupling::Interface;
}

// XSPH by default only where water meets a deforming soil slide under the interface coupling:
// there it keeps the water from streaming into the slide (docs/physics.md §4); elsewhere it would
// only smooth the flow (the Buchner plateau falls from 0.36 to 0.28 ρgH with it).
double default_xsph_epsilon(const scene::Scene& s) {
  return water_meets_soil_at_an_interface(s) ? d::xsph_epsilon_interface : 0.0;
}

// The gated separation by default at the same place: without it the phases interleave and
// water ends up inside the slide (117 particles in the slow slide at Δx = 1 cm by 2 s, 1 with
// it; docs/notes/water_enclosed_by_slide.md). Its gate keeps it off wherever the interface is where it should be.
double default_interface_separation(const scene::Scene& s) {
  return water_meets_soil_at_an_interface(s) ? d::interface_separation : 0.0;
}

// The drainage of trapped water by default wherever the separation is on: the separation's
// pushes cancel round a water particle the soil has closed round on every side, and the fine
// runs (Δx = 1 cm) left 1 (slow slide) and 2 (H1) such particles inside without it, none with
// it (docs/notes/water_enclosed_by_slide.md).
bool default_interface_drainage(const scene::Scene& s) { return scene::interface_drainage_can_act(s.numerics); }

// The consistent stress diffusion by default where a slide is cohesive: the plain form relaxes
// the bending stress of a cohesive body at its free surfaces and the body creeps (a 5 cm
// cantilever of c = 5 kPa soil sags steadily and, without artificial stress, breaks off;
// tests/validation/soil_validation_test.cpp). Cohesionless scenes keep the plain form they
// were validated with.
scene::StressRegularisation default_stress_regularisation(const scene::Scene& s) {
  return scene::has_cohesive_slide(s) ? scene::StressRegularisation::ConsistentDiffusion
                                      : scene::StressRegularisation::Diffusion;
}

}  // namespace

scene::Scene to_scene(const v1::Scenario& s) {
  scene::Scene out;
  out.name = s.name();
  out.description = s.description();
  out.dimension = s.dimension() == 0 ? 2 : s.dimension();
  if (s.domain().has_box()) out.domain = box(s.domain().box());
  if (s.resolution().has_dx()) out.dx = s.resolution().dx();
  if (s.resolution().has_particles_across_slide()) out.particles_across_slide = s.resolution().particles_across_slide();
  out.gravity = s.has_gravity() ? vec(s.gravity()) : scene::Vec3(0.0, d::gravity_y, 0.0);
  out.wall_friction = (s.terrain().has_wall_friction_deg() ? s.terrain().wall_friction_deg() : d::wall_friction_deg) * kRad;
  for (const auto& w : s.terrain().walls()) out.walls.push_back(wall(w, out.wall_friction));
  out.water = water(s.water());
  for (const auto& sl : s.slides()) out.slides.push_back(slide(sl));
  for (const auto& g : s.gauges()) out.gauges.push_back({g.name(), g.x(), g.z(), g.sampling_interval()});
  for (const auto& p : s.probes()) {
    scene::Probe probe;
    probe.name = p.name();
    probe.kind = probe_kind(p.kind());
    probe.position = vec(p.position());
    if (p.has_position_end()) probe.position_end = vec(p.position_end());
    if (p.has_window()) probe.window = box(p.window());
    probe.sampling_interval = p.sampling_interval();
    probe.front_direction = front_direction(p.front_direction());
    probe.min_thickness = p.min_thickness();
    out.probes.push_back(probe);
  }
  const auto& r = s.run();
  out.run = {r.end_time(), r.output_interval(), r.checkpoint_interval(),
             r.sample_interval() != 0.0 ? r.sample_interval() : d::sample_interval, r.threads()};
  out.numerics = numerics(s.numerics());
  if (!s.numerics().has_xsph_epsilon()) out.numerics.xsph_epsilon = default_xsph_epsilon(out);
  if (!s.numerics().has_interface_separation()) out.numerics.interface_separation = default_interface_separation(out);
  if (!s.numerics().has_interface_drainage()) out.numerics.interface_drainage = default_interface_drainage(out);
  if (s.numerics().stress_regularisation() == v1::STRESS_REGULARISATION_UNSPECIFIED) {
    out.numerics.stress_regularisation = default_stress_regularisation(out);
  }
  return out;
}

v1::ValidationReport to_proto(const scene::Report& report) {
  v1::ValidationReport out;
  out.set_valid(report.valid());
  for (const auto& i : report.issues) {
    auto* issue = out.add_issues();
    issue->set_severity(i.severity == scene::Severity::Error ? v1::SEVERITY_ERROR : v1::SEVERITY_WARNING);
    issue->set_field_path(i.field_path);
    issue->set_message(i.message);
  }
  const auto& e = report.estimate;
  auto* est = out.mutable_estimate();
  est->set_water_particles(e.water_particles);
  est->set_soil_particles(e.soil_particles);
  est->set_rigid_particles(e.rigid_particles);
  est->set_wall_particles(e.wall_particles);
  est->set_total_particles(e.total_particles);
  est->set_dx(e.dx);
  est->set_smoothing_length(e.smoothing_length);
  est->set_sound_speed(e.sound_speed);
  est->set_soil_sound_speed(e.soil_sound_speed);
  est->set_time_step(e.time_step);
  est->set_time_step_limit(e.time_step_limit);
  est->set_steps(e.steps);
  est->set_memory_bytes(e.memory_bytes);
  est->set_eta_seconds(e.eta_seconds);
  return out;
}

v1::ValidationReport validate_scenario(const v1::Scenario& scenario, const scene::Limits& limits,
                                       const scene::Budget* budget) {
  return to_proto(scene::validate(to_scene(scenario), limits, budget));
}

}  // namespace landslide::scenefile

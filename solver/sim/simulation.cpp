#include "sim/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/adami_wall.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/cubic_spline.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/lattice_gradient_normalisation.hpp"
#include "physics/laminar_viscosity.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/shepard_stress.hpp"
#include "physics/soil_water_coupling.hpp"
#include "physics/wall_repulsion.hpp"
#include "physics/wendland_c2.hpp"
#include "physics/xsph.hpp"
#include "scene/particle_layout.hpp"
#include "interactions/water_soil_interface.hpp"
#include "interactions/water_soil_seepage.hpp"
#include "interactions/water_wall.hpp"
#include "interactions/water_water.hpp"
#include "sim/soil_evaluation.hpp"

namespace landslide::sim {

using sph::Field;
using sph::Vec;

namespace {

constexpr std::uint8_t kWater = static_cast<std::uint8_t>(scene::Phase::Water);
constexpr std::uint8_t kWall = static_cast<std::uint8_t>(scene::Phase::Wall);
constexpr std::uint8_t kSoil = static_cast<std::uint8_t>(scene::Phase::Soil);
constexpr std::uint8_t kLost = static_cast<std::uint8_t>(scene::Phase::Lost);
// Water and soil are the phases the integrator moves (Phase::Water = 0, Soil = 1).
constexpr bool moves(std::uint8_t phase) { return phase <= kSoil; }
// The neighbour lists' skin in units of h. A skin s lists (1 + s/2)^D times
// the pairs inside the support and lasts s/(2 u) steps at a fastest travel of u h a step; the
// reference dam break's surge reaches u = 0.014, and storage is re-sorted (which rebuilds the
// lists) every ten steps by default, so a wider skin than 0.2 buys few builds for many pairs.
constexpr double kSkin = 0.2;

const char* phase_name(std::uint8_t p) {
  switch (static_cast<scene::Phase>(p)) {
    case scene::Phase::Water: return "water";
    case scene::Phase::Soil: return "soil";
    case scene::Phase::Rigid: return "rigid";
    case scene::Phase::Wall: return "wall";
    case scene::Phase::Lost: return "lost";
  }
  return "?";
}

}  // namespace

std::string Diagnostic::message() const {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s at t = %.6g s: particle %lld (%s) near x = %.4g, y = %.4g", quantity.c_str(), time,
                static_cast<long long>(particle), phase.c_str(), x, y);
  std::string out = buf;
  if (value != 0.0) {
    std::snprintf(buf, sizeof buf, " (value %.4g)", value);
    out += buf;
  }
  if (!advice.empty()) out += "; " + advice;
  return out;
}

template <int D>
Simulation<D>::Simulation(Config<D> config, InitialParticles<D>&& init)
    : config_(std::move(config)),
      eos_(config_.water.rho0, config_.water.c0 > 0 ? config_.water.c0 : 1.0),
      store_(init.size(), {config_.plan.soil, config_.plan.xsph, config_.plan.soil_consistent_diffusion, config_.plan.separation}, typename sph::ParticleStore<D>::Deferred{}),
      // Cells of h + skin/2 searched two deep, so that the walk reaches the lists' 2h + skin: 5x5
      // cells hold fewer non-neighbours than 3x3 of 2h + skin.
      grid_(config_.grid_lo, config_.grid_hi, config_.h * (1.0 + 0.5 * kSkin), init.size(), 2),
      lists_(init.size()),
      skin_(kSkin * config_.h),
      cubic_(physics::normalised_on_lattice<D>(physics::CubicSpline<D>(config_.h), config_.dx)),
      wendland_(physics::normalised_on_lattice<D>(physics::WendlandC2<D>(config_.h), config_.dx)) {
  const std::size_t n = init.size();
  // Each initial field is freed as soon as the store holds it, so the run's peak memory is
  // the store's, not the store's plus a second copy of the particles.
  auto take = [&](Field f, auto& from, std::size_t per_particle) {
    store_.allocate(f);
    using Vector = std::decay_t<decltype(from)>;
    if (from.size() == n * per_particle) {
      std::copy(from.begin(), from.end(), reinterpret_cast<typename Vector::value_type*>(store_.raw(f)));
    }
    Vector().swap(from);
  };
  take(Field::Position, init.x, 1);
  take(Field::Velocity, init.v, 1);
  take(Field::Density, init.rho, 1);
  take(Field::Pressure, init.p, 1);
  take(Field::Phase, init.phase, 1);
  take(Field::Flags, init.flags, 1);
  if (config_.plan.soil) {
    constexpr int K = physics::kStressComponents<D>;
    take(Field::Body, init.body, 1);
    take(Field::WallNormal, init.wall_normal, 1);
    take(Field::Stress, init.stress, K);
    store_.allocate(Field::StressPred);
    std::copy(store_.f64(Field::Stress), store_.f64(Field::Stress) + n * K, store_.f64(Field::StressPred));
  }
  store_.allocate_all();
  if (config_.plan.drainage) {
    lattice_sum_ = config_.kernel == scene::Kernel::WendlandC2 ? physics::lattice_kernel_sum<D>(wendland_, config_.dx)
                                                               : physics::lattice_kernel_sum<D>(cubic_, config_.dx);
  }
  std::int32_t* id = store_.i32(Field::Id);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<std::int32_t>(i);
    if (phase[i] == kWater) ++fluid_count_;
    if (phase[i] == kSoil) ++soil_count_;
  }
  const Vec<D>* v = store_.vec(Field::Velocity);
  const double* rho = store_.f64(Field::Density);
  if (config_.plan.seepage) start_partial_density();
  // Rates at t = 0, so that the first half kick has them.
  std::copy(v, v + n, store_.vec(Field::VelocityPred));
  std::copy(rho, rho + n, store_.f64(Field::DensityPred));
  evaluate_rates();
  initial_problem_ = check_and_choose_dt();
  if (!initial_problem_ && outside_ > 0) {
    for (std::size_t i = 0; i < store_.size(); ++i) {
      if (grid_.parked(i)) {
        initial_problem_ = diagnose(i, "outside the domain at t = 0", 0.0, "the initial layout does not fit the grid");
        break;
      }
    }
  }
}

// Seepage coupling: water near or inside a slide starts at the partial density n ρ(p) of its
// initial pressure, so that the true density ρ̄/n gives that pressure back (seepage_coupling.hpp).
// n is the porosity an evaluation's water pre-pass finds; the rates it leaves are recomputed.
template <int D>
void Simulation<D>::start_partial_density() {
  const std::size_t n = store_.size();
  double* rho = store_.f64(Field::Density);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  std::copy(rho, rho + n, store_.f64(Field::DensityPred));
  evaluate_rates();
  const double* porosity = store_.f64(Field::Porosity);
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] == kWater) rho[i] *= porosity[i];
  }
}

template <int D>
void Simulation<D>::restore(double time, double dt, std::int64_t step, std::int64_t drained) {
  time_ = eval_time_ = time;
  dt_ = dt;
  step_ = step;
  drained_ = drained;
  lists_stale_ = true;  // the positions are the checkpoint's
  const std::uint8_t* phase = store_.u8(Field::Phase);
  lost_ = std::count(phase, phase + store_.size(), static_cast<std::uint8_t>(scene::Phase::Lost));
}

// Water or soil over a side wall has left the tank even while the grid's padding still holds
// it: parked now, it is taken out of the run (handle_outside) before it can fall down behind
// the wall and reach the walls from their back. A lost particle stays parked wherever it was
// lost, so that no pair loop takes it for water. The grid is binned only to rebuild the lists
// (their sums do not depend on when), when they are stale or a particle may have crossed the skin.
template <int D>
void Simulation<D>::update_neighbours(double support2) {
  if (!lists_stale_ && 2.0 * drift_ <= skin_) return;
  bin_particles();
  const Vec<D>* x = store_.vec(Field::Position);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();
  const double reach = std::sqrt(support2) + skin_;
  // Water and soil gather every phase; walls gather the water and soil they extrapolate from.
  lists_.build(grid_, x, reach * reach, threads,
               [&](std::size_t i) { return phase[i] != kLost; },
               [&](std::size_t i, std::size_t j) {
                 const std::uint8_t pj = phase[j];
                 if (pj == kWater) return kListWater;
                 if (pj == kSoil) return kListSoil;
                 return pj == kWall && phase[i] != kWall ? kListWall : -1;
               });
  drift_ = 0.0;
  lists_stale_ = false;
}

template <int D>
void Simulation<D>::bin_particles() {
  const Vec<D>* x = store_.vec(Field::Position);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();
  outside_ = grid_.build(x, store_.size(), threads, [&](std::size_t i) {
    return phase[i] == kLost || (moves(phase[i]) && over_a_side(x[i]));
  });
}

template <int D>
void Simulation<D>::evaluate_rates() {
  // The coupling is a template switch, so a water-only or soil-only run keeps its plain loops.
  const CouplingMode mode = !config_.plan.soil_water ? CouplingMode::None
                            : config_.plan.seepage   ? CouplingMode::Seepage
                                                     : CouplingMode::Interface;
  auto run = [&](const auto& kernel) {
    switch (mode) {
      case CouplingMode::None: evaluate<CouplingMode::None>(kernel); break;
      case CouplingMode::Interface: evaluate<CouplingMode::Interface>(kernel); break;
      case CouplingMode::Seepage: evaluate<CouplingMode::Seepage>(kernel); break;
    }
  };
  if (config_.kernel == scene::Kernel::WendlandC2) {
    run(wendland_);
  } else {
    run(cubic_);
  }
}

template <int D>
template <CouplingMode C, typename Kernel>
void Simulation<D>::evaluate(const Kernel& kernel) {
  constexpr bool kInterface = C == CouplingMode::Interface, kSeepage = C == CouplingMode::Seepage;
  const std::size_t n = store_.size();
  const Vec<D>* x = store_.vec(Field::Position);
  Vec<D>* vp = store_.vec(Field::VelocityPred);
  double* rp = store_.f64(Field::DensityPred);
  double* p = store_.f64(Field::Pressure);
  sph::VecF<D>* a = store_.vecf(Field::Acceleration);
  float* drho = store_.f32(Field::DensityRate);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const std::uint8_t* flags = store_.u8(Field::Flags);
  float* pterm = store_.f32(Field::PressureTerm);
  float* vol = store_.f32(Field::Volume);
  const WaterModel& w = config_.water;
  const double m = w.mass;
  const double support2 = std::pow(Kernel::support * config_.h, 2);
  const Vec<D> g = config_.gravity;
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();

  update_neighbours(support2);
  // Calls f(j, r²) for each partner j in `group` of particle i inside the support, in storage order.
  auto near = [&](std::size_t i, int group, auto&& f) {
    sph::for_each_within<D>(lists_.group(i, group), x, x[i], support2,
                            [&](std::size_t j, const Vec<D>&, double r2) { f(j, r2); });
  };
  const std::uint8_t* body = config_.plan.soil ? store_.u8(Field::Body) : nullptr;
  double* porosity = kSeepage ? store_.f64(Field::Porosity) : nullptr;
  double* drag = kSeepage ? store_.f64(Field::DragRate) : nullptr;
  const physics::SeepageCoupling& seep = config_.seepage;
  const std::vector<SoilMaterial>& materials = config_.soil.materials;
  // The interface separation's gate needs each particle's share of the other phase.
  const bool separate = kInterface && config_.plan.separation;
  float* share = separate ? store_.f32(Field::InterfaceShare) : nullptr;
  float* share_next = separate ? store_.f32(Field::InterfaceShareNext) : nullptr;

  // Fluid pressure from the predicted density; under the seepage coupling from the true
  // density ρ̄/n, n the porosity the soil leaves the water (seepage_coupling.hpp).
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] != kWater) continue;
    double n_i = 1.0;
    if constexpr (kSeepage) {
      double solid = 0.0, kappa = 0.0;
      near(i, kListSoil, [&](std::size_t j, double r2) {
        const SoilMaterial& mat = materials[body[j]];
        const double w_ij = kernel.w(std::sqrt(r2)), vol_s = mat.mass / rp[j];
        const double n_s = mat.seepage.porosity(rp[j]);
        solid += (1.0 - n_s) * vol_s * w_ij;
        kappa += seep.beta(mat.seepage, n_s, (vp[i] - vp[j]).norm()) * vol_s * w_ij;
      });
      n_i = std::clamp(1.0 - solid, 0.05, 1.0);
      porosity[i] = n_i;
      drag[i] = kappa / rp[i];
    }
    p[i] = eos_.pressure(rp[i] / n_i);
    pterm[i] = static_cast<float>(n_i * p[i] / (rp[i] * rp[i]));
    vol[i] = static_cast<float>(m / rp[i]);
  }

  if constexpr (kSeepage) {
    // Soil: its porosity, the pore pressure (the Shepard mean of the water around it; 0 where
    // it is dry: it tells the stress diffusion the soil is submerged) and its drag rate.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoil) continue;
      const SoilMaterial& mat = materials[body[i]];
      const double n_s = mat.seepage.porosity(rp[i]);
      double w_sum = 0.0, p_sum = 0.0, kappa = 0.0;
      near(i, kListWater, [&](std::size_t j, double r2) {
        const double vw = vol[j] * kernel.w(std::sqrt(r2));
        w_sum += vw;
        p_sum += p[j] * vw;
        kappa += seep.beta(mat.seepage, n_s, (vp[i] - vp[j]).norm()) * vw;
      });
      const double ps = w_sum > 0.0 ? p_sum / w_sum : 0.0;
      p[i] = ps;
      porosity[i] = n_s;
      drag[i] = kappa / rp[i];
    }
  }

  // Adami's sums over the water around particle i (a wall, or soil as a moving wall).
  // With `all`, also the kernel sum over every neighbour (the interface separation's share).
  auto water_sums = [&](std::size_t i, double* all = nullptr) {
    physics::AdamiWallSums<D> sums;
    const Vec<D> xi = x[i];
    near(i, kListWater, [&](std::size_t j, double r2) {
      const Vec<D> xij = xi - x[j];
      const double w_ij = kernel.w(std::sqrt(r2));
      if (all) *all += w_ij;
      // The true density: under the seepage coupling rp holds the partial density n ρ.
      sums.add(w_ij, p[j], kSeepage ? rp[j] / porosity[j] : rp[j], xij, vp[j]);
    });
    if (all) {
      auto add = [&](std::size_t, double r2) { *all += kernel.w(std::sqrt(r2)); };
      near(i, kListSoil, add);
      near(i, kListWall, add);
    }
    return sums;
  };

  // Walls: pressure, density and (no-slip) velocity extrapolated from the fluid.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] != kWall) continue;
    const physics::AdamiWallSums<D> sums = water_sums(i);
    // Negative extrapolated pressure would glue fluid to the wall: clamp at 0.
    const double pw = std::max(0.0, sums.pressure(g));
    p[i] = pw;
    rp[i] = eos_.density(pw);
    pterm[i] = static_cast<float>(pw / (rp[i] * rp[i]));
    vol[i] = static_cast<float>(m / rp[i]);
    vp[i] = (flags[i] & sph::kNoSlip) ? sums.no_slip_velocity(Vec<D>::Zero()) : Vec<D>::Zero();
  }

  const physics::ArtificialViscosity av{w.alpha, w.beta, config_.h};
  const physics::LaminarViscosity lam{w.nu, config_.h};
  const bool diffuse = w.diffusion != scene::DensityDiffusion::None && w.delta > 0.0;
  const physics::DensityDiffusion ddt{2.0 * w.delta * config_.h * w.c0,
                                      w.diffusion == scene::DensityDiffusion::Fourtakas, w.rho0,
                                      w.rho0 * g.norm() / eos_.b, 1.0 / physics::TaitEos::gamma};
  const bool laminar = w.laminar;
  const physics::WallRepulsion repulsion{0.01 * w.c0 * w.c0, config_.dx};
  const physics::SoilWaterInterface coupling{m, w.c0, {w.alpha, 0.0, config_.h}, repulsion, eos_, w.rho0 * g.norm(),
                                             config_.still_water_level, w.interface_separation};
  const bool xsph = config_.plan.xsph;
  sph::VecF<D>* xsph_v = xsph ? store_.vecf(Field::XsphVelocity) : nullptr;
  const interactions::WaterWater<D, Kernel> water_water{kernel, support2, m, w.c0, w.xsph_epsilon, av, lam, ddt,
                                                        x, vp, rp, pterm, vol, porosity};
  const interactions::WaterOptions water_options{laminar, diffuse, xsph, kSeepage};
  const interactions::WaterWall<D, Kernel> water_wall{kernel, support2, m, w.c0, laminar, av, lam, repulsion,
                                                      x, vp, rp, pterm, flags};
  // The water–soil interaction of the run's coupling (none: a type that is never called).
  using WaterSoil = std::conditional_t<kInterface, interactions::WaterSoilInterface<D, Kernel>,
                                       interactions::WaterSoilSeepage<D, Kernel>>;
  const WaterSoil water_soil = [&] {
    if constexpr (kInterface) {
      return WaterSoil{kernel, support2, m, w.xsph_epsilon, separate, xsph, &coupling, &materials, x, vp, rp, pterm, body, share};
    } else {
      return WaterSoil{kernel, support2, dt_, &config_.seepage, &materials, x, vp, rp, p, porosity, drag, body};
    }
  }();

  if constexpr (kInterface) {
    // Soil particles: the pressure of a wall moving with them (soil_water_coupling.hpp), from
    // their water neighbours and their acceleration at the last evaluation; inside the slide,
    // the hydrostatic pore pressure.
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoil) continue;
      double all = 0.0;
      const physics::AdamiWallSums<D> sums = water_sums(i, separate ? &all : nullptr);
      const double ps = sums.w_sum > 0.0 ? std::max(0.0, sums.pressure(Vec<D>(g - a[i].template cast<double>())))
                                         : coupling.pore_pressure(x[i][sph::kVertical]);
      const double rhos = eos_.density(ps);
      p[i] = ps;
      pterm[i] = static_cast<float>(ps / (rhos * rhos));
      if (separate) share[i] = static_cast<float>(all > 0.0 ? sums.w_sum / all : 0.0);
    }
  }

#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] != kWater) continue;
    double w_soil = 0.0;
    interactions::WaterSums<D> sums;
    const auto partners = lists_.group(i, kListWater);
    water_water.gather(water_options, i, partners.begin(), partners.end(), sums);
    const auto walls = lists_.group(i, kListWall);
    water_wall.gather(i, walls.begin(), walls.end(), sums);
    const auto soil = lists_.group(i, kListSoil);
    if constexpr (kInterface) w_soil = water_soil.gather(i, soil.begin(), soil.end(), sums);
    if constexpr (kSeepage) water_soil.gather(i, soil.begin(), soil.end(), sums);
    a[i] = Vec<D>(g + sums.acc).template cast<float>();
    drho[i] = static_cast<float>(sums.rate);
    if (xsph) xsph_v[i] = sums.drift.template cast<float>();
    if (separate) {
      // The whole kernel sum only for the few water particles that touch soil.
      double w_all = 0.0;
      if (w_soil > 0.0) {
        auto add = [&](std::size_t, double r2) { w_all += kernel.w(std::sqrt(r2)); };
        for (const int group : {kListWater, kListSoil, kListWall}) near(i, group, add);
      }
      share_next[i] = static_cast<float>(w_soil > 0.0 ? w_soil / w_all : 0.0);
    }
  }

  if (config_.plan.soil) {
    soil_wall_extrapolation<D>(config_, kernel, store_, lists_, threads);
    SoilEvaluation<D, Kernel>(config_, kernel, store_, lists_, dt_, threads, kInterface ? &coupling : nullptr,
                              kSeepage ? &config_.seepage : nullptr, eval_time_)
        .run();
    if (config_.plan.rigid_free) rigid_body_rates();
  }
  if (separate) {
    // Both sides of every pair have read the water's share of the last evaluation.
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] == kWater) share[i] = share_next[i];
    }
  }
}

// The freely sliding body's one acceleration (rigid_body_contact.hpp): gravity, the mean of the
// water's reactions on its particles, and the walls its particles touch. A serial sum in
// storage order, so the result does not depend on the thread count.
template <int D>
void Simulation<D>::rigid_body_rates() {
  const Vec<D>* x = store_.vec(Field::Position);
  const Vec<D>* vp = store_.vec(Field::VelocityPred);
  const Vec<D>* wall_normal = store_.vec(Field::WallNormal);
  sph::VecF<D>* a = store_.vecf(Field::Acceleration);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const std::uint8_t* body = store_.u8(Field::Body);
  const SoilModel& soil = config_.soil;
  rigid_contact_.clear();
  Vec<D> water = Vec<D>::Zero(), v = Vec<D>::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const physics::RigidSlide* rigid = phase[i] == kSoil ? soil.materials[body[i]].rigid() : nullptr;
    if (!rigid || !rigid->free_sliding) continue;
    water += a[i].template cast<double>();
    v = vp[i];
    ++count;
    for (const std::int32_t k : lists_.group(i, kListWall)) {
      const auto j = static_cast<std::size_t>(k);
      if (!physics::RigidContact<D>::touches(x[i] - x[j], wall_normal[j], config_.dx)) continue;
      const SoilWallContact& wall = soil.walls[body[j]];
      const double wall_mu = wall.contact == scene::WallContact::FreeSlip ? 0.0 : wall.mu;
      rigid_contact_.add(wall_normal[j], rigid->basal_mu.value_or(wall_mu));
    }
  }
  if (count == 0) return;
  const Vec<D> acc = rigid_contact_.constrain(Vec<D>(config_.gravity + water / static_cast<double>(count)), v, dt_);
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const physics::RigidSlide* rigid = phase[i] == kSoil ? soil.materials[body[i]].rigid() : nullptr;
    if (rigid && rigid->free_sliding) a[i] = acc.template cast<float>();
  }
}

template <int D>
std::optional<Diagnostic> Simulation<D>::step() {
  if (initial_problem_) return initial_problem_;
  const std::size_t n = store_.size();
  Vec<D>* x = store_.vec(Field::Position);
  Vec<D>* v = store_.vec(Field::Velocity);
  Vec<D>* vp = store_.vec(Field::VelocityPred);
  double* rho = store_.f64(Field::Density);
  double* rp = store_.f64(Field::DensityPred);
  const sph::VecF<D>* a = store_.vecf(Field::Acceleration);
  const float* drho = store_.f32(Field::DensityRate);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const std::uint8_t* body = config_.plan.rigid || config_.plan.soil_density_floor ? store_.u8(Field::Body) : nullptr;
  const bool floored = config_.plan.soil_density_floor;
  const auto& materials = config_.soil.materials;
  // The density floor of particle i's soil, or none.
  auto floor_of = [&](std::size_t i) -> const physics::SoilDensityFloor* {
    return floored && phase[i] == kSoil ? &materials[body[i]].density_floor : nullptr;
  };
  // Only the water's evaluation writes an XSPH velocity; soil's stays zero.
  const sph::VecF<D>* xsph_v = config_.plan.xsph ? store_.vecf(Field::XsphVelocity) : nullptr;
  const double dt = dt_;
  const double half = 0.5 * dt;
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();

  double travel2 = 0.0;  // the longest drift of the step, squared (the lists' skin spends it)
  bool escaped = false;  // water or soil left the grid or went over a side: the lists are rebuilt
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : travel2) reduction(|| : escaped)
  for (std::size_t i = 0; i < n; ++i) {
    if (!moves(phase[i])) continue;
    const Vec<D> ai = a[i].template cast<double>();
    v[i] += half * ai;
    rho[i] += half * drho[i];
    const physics::SoilDensityFloor* floor = floor_of(i);
    if (floor) rho[i] = floor->apply(rho[i]);
    const Vec<D> x0 = x[i];
    x[i] += dt * v[i];
    if (xsph_v) x[i] += dt * xsph_v[i].template cast<double>();
    travel2 = std::max(travel2, (x[i] - x0).squaredNorm());
    if (grid_.cell_index(x[i]) < 0 || over_a_side(x[i])) escaped = true;
    vp[i] = v[i] + half * ai;
    rp[i] = rho[i] + half * drho[i];
    if (floor) rp[i] = floor->apply(rp[i]);
  }
  if (config_.plan.soil) kick_soil_stress(half, true);
  drift_ += std::sqrt(travel2);
  if (escaped) lists_stale_ = true;

  eval_time_ = time_ + dt;
  evaluate_rates();
  if (outside_ > 0) {
    if (auto d = handle_outside()) return d;
  }

#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (!moves(phase[i])) continue;
    v[i] += half * a[i].template cast<double>();
    rho[i] += half * drho[i];
    if (const auto* floor = floor_of(i)) rho[i] = floor->apply(rho[i]);
    // A rigid body moves as one: damping some of its particles would tear it.
    if (phase[i] == kSoil && config_.plan.rigid && materials[body[i]].rigid()) continue;
    for (const auto& zone : config_.damping) v[i] *= zone.factor(x[i][0], dt);
  }
  if (config_.plan.soil) kick_soil_stress(half, false);
  if (config_.plan.soil_shepard && (step_ + 1) % config_.shepard_interval == 0) shepard_stress();
  time_ += dt;
  if (config_.plan.rigid) rigid_body_velocity();
  if (config_.plan.drainage) drain_trapped_water();
  ++step_;

  if (config_.sort_interval > 0 && step_ % config_.sort_interval == 0) {
    // Storage follows the cell order, so neighbours sit close in memory. The cells are binned
    // here, not taken from the lists' last build: when that was depends on the drift since the
    // run (or its resumption) began, and the order must depend on the positions alone.
    bin_particles();
    store_.permute(grid_.sorted());
    lists_stale_ = true;
  }
  return check_and_choose_dt();
}

// Trapped water trades places with the soil above it (trapped_water_drainage.hpp). At the step's
// end the positions are those of its evaluation, so the grid and the water's shares of soil are
// current. Serial in storage order, so the trades do not depend on the thread count; a trapped
// particle is rare (none in most steps), and the screen is one compare per water particle.
template <int D>
void Simulation<D>::drain_trapped_water() {
  const std::size_t n = store_.size();
  Vec<D>* x = store_.vec(Field::Position);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const float* share = store_.f32(Field::InterfaceShare);
  const double* p = store_.f64(Field::Pressure);
  const std::uint8_t* body = store_.u8(Field::Body);
  const physics::TrappedWaterDrainage rule{lattice_sum_, config_.dx};
  auto drain = [&](const auto& kernel) {
    const double support2 = std::pow(std::remove_cvref_t<decltype(kernel)>::support * config_.h, 2);
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kWater || !(share[i] > physics::TrappedWaterDrainage::kSlideShare)) continue;
      if (!physics::TrappedWaterDrainage::squeezed(p[i])) continue;
      double soil = 0.0, all = 0.0, best = 0.0;
      std::size_t partner = n;
      auto add = [&](std::size_t, const Vec<D>&, double r2) { all += kernel.w(std::sqrt(r2)); };
      sph::for_each_within<D>(lists_.group(i, kListWater), x, x[i], support2, add);
      sph::for_each_within<D>(lists_.group(i, kListWall), x, x[i], support2, add);
      sph::for_each_within<D>(lists_.group(i, kListSoil), x, x[i], support2, [&](std::size_t j, const Vec<D>&, double r2) {
        const double w = kernel.w(std::sqrt(r2));
        all += w;
        soil += w;
        if (config_.soil.materials[body[j]].rigid()) return;  // a rigid body's particles keep their places
        const double score = rule.partner_score<D>(Vec<D>(x[j] - x[i]), sph::kVertical);
        if (score > best) best = score, partner = j;
      });
      if (partner == n || !rule.trapped(soil, all)) continue;
      std::swap(x[i], x[partner]);
      ++drained_;
      lists_stale_ = true;
    }
  };
  if (config_.kernel == scene::Kernel::WendlandC2) drain(wendland_);
  else drain(cubic_);
}

// A prescribed body's velocity is its keyframes' at the step's end, exactly: the kicks' trapezoid
// of a piecewise-constant acceleration would drift off it at every keyframe. A freely sliding
// body loses the part of its velocity that approaches a wall it touches (a plastic impact).
template <int D>
void Simulation<D>::rigid_body_velocity() {
  Vec<D>* v = store_.vec(Field::Velocity);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const std::uint8_t* body = store_.u8(Field::Body);
  for (std::size_t i = 0; i < store_.size(); ++i) {
    if (phase[i] != kSoil) continue;
    const physics::RigidSlide* rigid = config_.soil.materials[body[i]].rigid();
    if (!rigid) continue;
    v[i] = rigid->free_sliding ? rigid_contact_.project(v[i]) : Vec<D>(rigid->motion.velocity(time_).template head<D>());
  }
}

// Soil stress and plastic strain follow the same kick-drift-kick as ρ: half kick, predictor
// for the evaluation, closing half kick; each slide's law advances the state it keeps.
template <int D>
void Simulation<D>::kick_soil_stress(double half, bool opening) {
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();
  for (std::size_t b = 0; b < config_.soil.materials.size(); ++b) {
    std::visit([&](const auto& law) { kick_slide_state<D>(law, static_cast<std::uint8_t>(b), store_, half, opening, threads); },
               config_.soil.materials[b].law);
  }
}

// The Shepard stress filter (shepard_stress.hpp) over each Drucker–Prager slide, on the cells
// of this step's evaluation (positions have not moved since). The predicted stress is free
// between steps (the next opening kick rewrites it), so it holds the filtered values.
template <int D>
void Simulation<D>::shepard_stress() {
  constexpr int K = physics::kStressComponents<D>;
  const std::size_t n = store_.size();
  const Vec<D>* x = store_.vec(Field::Position);
  const double* rho = store_.f64(Field::Density);
  double* stress = store_.f64(Field::Stress);
  double* filtered = store_.f64(Field::StressPred);
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const std::uint8_t* body = store_.u8(Field::Body);
  const auto& materials = config_.soil.materials;
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();
  auto filter = [&](const auto& kernel) {
    const double support2 = std::pow(std::remove_cvref_t<decltype(kernel)>::support * config_.h, 2);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoil) continue;
      const SoilMaterial& mat = materials[body[i]];
      if (!mat.skeleton()) continue;
      physics::ShepardStressSums<D> sums;
      sums.add(mat.mass / rho[i], kernel.w(0.0), &stress[i * K]);
      sph::for_each_within<D>(lists_.group(i, kListSoil), x, x[i], support2, [&](std::size_t j, const Vec<D>&, double r2) {
        if (body[j] == body[i]) sums.add(mat.mass / rho[j], kernel.w(std::sqrt(r2)), &stress[j * K]);
      });
      sums.result(&stress[i * K], &filtered[i * K]);
    }
  };
  if (config_.kernel == scene::Kernel::WendlandC2) filter(wendland_);
  else filter(cubic_);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] != kSoil || !materials[body[i]].skeleton()) continue;
    std::copy_n(&filtered[i * K], K, &stress[i * K]);
  }
}

// Beyond one of the domain's sides and above that side's walls: over the wall, out of the tank.
template <int D>
bool Simulation<D>::over_a_side(const sph::Vec<D>& x) const {
  const double y = x[sph::kVertical];
  return (x[0] < config_.domain_lo[0] && y > config_.side_wall_top[0]) ||
         (x[0] > config_.domain_hi[0] && y > config_.side_wall_top[1]);
}

// Water or soil above the domain's top, or over a side wall, left through the open air (a
// splash over a wall) and is taken out of the run; anywhere else it can only have gone through
// a wall: a failure.
template <int D>
std::optional<Diagnostic> Simulation<D>::handle_outside() {
  Vec<D>* x = store_.vec(Field::Position);
  Vec<D>* v = store_.vec(Field::Velocity);
  std::uint8_t* phase = store_.u8(Field::Phase);
  for (std::size_t i = 0; i < store_.size(); ++i) {
    if (!grid_.parked(i) || !moves(phase[i])) continue;
    if (!std::isfinite(x[i].squaredNorm())) {
      return diagnose(i, std::isfinite(v[i].squaredNorm()) ? "NaN in position" : "NaN in velocity", 0.0,
                      "numerical blow-up");
    }
    if (x[i][sph::kVertical] > config_.domain_hi[sph::kVertical] || over_a_side(x[i])) {
      phase[i] = static_cast<std::uint8_t>(scene::Phase::Lost);
      v[i] = Vec<D>::Zero();
      ++lost_;
    } else {
      return diagnose(i, "particle escaped through a wall", 0.0,
                      "a wall too thin for the flow, or a blow-up; try a smaller CFL or check the walls");
    }
  }
  return std::nullopt;
}

template <int D>
Diagnostic Simulation<D>::diagnose(std::size_t i, std::string quantity, double value, std::string advice) const {
  Diagnostic d;
  d.quantity = std::move(quantity);
  d.particle = store_.i32(Field::Id)[i];
  d.phase = phase_name(store_.u8(Field::Phase)[i]);
  const Vec<D>& xi = store_.vec(Field::Position)[i];
  d.x = xi[0];
  d.y = xi[1];
  if constexpr (D == 3) d.z = xi[2];
  d.value = value;
  d.time = time_;
  d.advice = std::move(advice);
  return d;
}

template <int D>
std::optional<Diagnostic> Simulation<D>::check_and_choose_dt() {
  const std::size_t n = store_.size();
  const Vec<D>* x = store_.vec(Field::Position);
  const Vec<D>* v = store_.vec(Field::Velocity);
  const sph::VecF<D>* a = store_.vecf(Field::Acceleration);
  const double* rho = store_.f64(Field::Density);
  double* p = store_.f64(Field::Pressure);
  const double* stress = config_.plan.soil ? store_.f64(Field::Stress) : nullptr;
  const std::uint8_t* phase = store_.u8(Field::Phase);
  const double* porosity = config_.plan.seepage ? store_.f64(Field::Porosity) : nullptr;
  const int threads = config_.threads > 0 ? config_.threads : omp_get_max_threads();
  double v2max = 0.0, a2max = 0.0;
  bool bad = false;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : v2max, a2max) reduction(|| : bad)
  for (std::size_t i = 0; i < n; ++i) {
    if (!moves(phase[i])) continue;
    const double v2 = v[i].squaredNorm(), a2 = a[i].template cast<double>().squaredNorm();
    // NaN fails every comparison, so a non-finite state shows up as "bad".
    if (!(v2 < config_.speed_limit * config_.speed_limit) || !(a2 < 1e300) || !std::isfinite(rho[i]) ||
        !std::isfinite(x[i].squaredNorm())) {
      bad = true;
    }
    v2max = std::max(v2max, v2);
    a2max = std::max(a2max, a2);
    // Pressure at the step boundary, for probes and output; soil's is its mean stress −I1/3.
    if (phase[i] == kWater) {
      // Under the seepage coupling ρ is the partial density n ρ, n from the last evaluation.
      p[i] = eos_.pressure(porosity && porosity[i] > 0.0 ? rho[i] / porosity[i] : rho[i]);
    } else {
      p[i] = -physics::first_invariant(physics::unpack_stress<D>(&stress[i * physics::kStressComponents<D>])) / 3.0;
    }
  }
  if (bad) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!moves(phase[i])) continue;
      if (!std::isfinite(x[i].squaredNorm())) return diagnose(i, "NaN in position", 0.0, "numerical blow-up");
      if (!std::isfinite(v[i].squaredNorm())) return diagnose(i, "NaN in velocity", 0.0, "numerical blow-up");
      if (!std::isfinite(rho[i])) return diagnose(i, "NaN in density", 0.0, "numerical blow-up");
      if (!(a[i].template cast<double>().squaredNorm() < 1e300)) return diagnose(i, "NaN in acceleration", 0.0, "numerical blow-up");
      if (!(v[i].norm() < config_.speed_limit)) {
        return diagnose(i, "runaway speed", v[i].norm(),
                        "faster than 10 c0: numerical blow-up; try a smaller CFL or a larger sound speed");
      }
    }
  }
  const double h = config_.h;
  // The fastest signal among the active materials: water's c0, the soil's P-wave speed.
  const double c = std::max(config_.plan.water ? config_.water.c0 : 0.0, config_.plan.soil ? config_.soil.c_max : 0.0);
  // A scene without a sound speed (a dry rigid slide) steps on at least gravity's √(g h), so
  // that a body at rest does not stride off into huge steps.
  const double signal = std::max({c + std::sqrt(v2max), std::sqrt(config_.gravity.norm() * h), 1e-3});
  double dt = config_.cfl * h / signal;
  if (a2max > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / std::sqrt(a2max)));
  if (config_.water.laminar && config_.water.nu > 0.0) dt = std::min(dt, 0.125 * h * h / config_.water.nu);
  if (config_.plan.bingham) dt = std::min(dt, 0.125 * h * h / config_.soil.nu_max);
  dt_ = dt;
  return std::nullopt;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace landslide::sim

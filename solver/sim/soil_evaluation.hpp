#pragma once
// The soil half of an evaluation (Bui et al. 2008; docs/physics.md §1.3, §1.5), used by
// Simulation::evaluate when the plan has soil:
//   1. wall particles take the stress and no-slip velocity extrapolated from the soil
//      (soil_wall_contact.hpp),
//   2. every soil particle gathers from soil and wall neighbours
//        dvᵢ/dt = Σⱼ mⱼ (σᵢ/ρᵢ² + σⱼ/ρⱼ² − Πᵢⱼ I)·∇ᵢWᵢⱼ + g      (stress divergence, α_Π viscosity)
//        dρᵢ/dt = Σⱼ mⱼ vᵢⱼ·∇ᵢWᵢⱼ                                 (continuity)
//        Lᵢ     = Σⱼ Vⱼ (vⱼ − vᵢ) ⊗ ∇ᵢWᵢⱼ                         (velocity gradient)
//      and its slide's law (physics/slide_material.hpp, chosen once per slide) turns Lᵢ into
//      the stress rate: Drucker–Prager constitutive rate + Jaumann rotation (+ stress
//      diffusion); for a Bingham slide its viscous stress 2 μ_eff D', which kick_slide_state
//      then combines with the pressure of the new density (the stress rate's slot carries it),
//   (a rigid slide, a law without stress, skips all of this: it moves by its prescribed
//   keyframes, or, sliding freely, gathers only the water's reaction for the body's sum,
//   rigid_body_contact.hpp),
//   3. with the interface coupling, water neighbours push back on the soil with the reaction
//      of the force the soil exerts on them as a moving wall, and the pore pressure acts on
//      the skeleton through soil and wall neighbours (soil_water_coupling.hpp); with the
//      seepage coupling, the water's p∇n pull and drag react on the soil (the pull's reactions
//      add up to the buoyancy −(1 − n)∇p, seepage_coupling.hpp); either way the soil's
//      continuity, velocity gradient and stress see soil and walls only.
// The pair terms are the kernels of interactions/ (soil_soil, soil_wall, soil_water), over the
// neighbour lists' groups; each particle writes only its own rates (gather, no atomics), and
// each group is in storage order, so results depend neither on the thread count nor on when
// the lists were built.
#include <omp.h>

#include <cmath>

#include "interactions/soil_soil.hpp"
#include "interactions/soil_wall.hpp"
#include "interactions/soil_water.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/renormalised_gradient.hpp"
#include "physics/rigid_slide.hpp"
#include "physics/slide_material.hpp"
#include "physics/soil_wall_contact.hpp"
#include "scene/particle_layout.hpp"
#include "sim/config.hpp"
#include "sim/list_groups.hpp"
#include "sph/particle_store.hpp"

namespace landslide::sim {

inline constexpr std::uint8_t kSoilPhase = static_cast<std::uint8_t>(scene::Phase::Soil);
inline constexpr std::uint8_t kWallPhase = static_cast<std::uint8_t>(scene::Phase::Wall);
inline constexpr std::uint8_t kWaterPhase = static_cast<std::uint8_t>(scene::Phase::Water);

// Walls take the stress and no-slip velocity extrapolated from the soil they list
// (soil_wall_contact.hpp).
template <int D, typename Kernel>
void soil_wall_extrapolation(const Config<D>& config, const Kernel& kernel, sph::ParticleStore<D>& store,
                             const Lists<D>& lists, int threads) {
  using sph::Field;
  using sph::Vec;
  constexpr int K = physics::kStressComponents<D>;
  const std::size_t n = store.size();
  const Vec<D>* x = store.vec(Field::Position);
  const Vec<D>* vp = store.vec(Field::VelocityPred);
  const double* rp = store.f64(Field::DensityPred);
  double* sp = store.f64(Field::StressPred);
  Vec<D>* vw = store.vec(Field::SoilWallVelocity);
  const std::uint8_t* phase = store.u8(Field::Phase);
  const double support2 = std::pow(Kernel::support * config.h, 2);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (phase[i] != kWallPhase) continue;
    physics::SoilWallSums<D> sums;
    sph::for_each_within<D>(lists.group(i, kListSoil), x, x[i], support2,
                            [&](std::size_t j, const Vec<D>& xij, double r2) {
                              sums.add(kernel.w(std::sqrt(r2)), &sp[j * K], rp[j], xij, vp[j]);
                            });
    sums.stress(config.gravity, &sp[i * K]);
    vw[i] = sums.no_slip_velocity();
  }
}

// The soil's rates of one evaluation: each slide's particles gather from their soil, wall and
// (coupled) water partners through the interaction kernels, and the slide's law, chosen once
// per slide, turns the sums into rates.
template <int D, typename Kernel>
class SoilEvaluation {
 public:
  static constexpr int K = physics::kStressComponents<D>;
  using Field = sph::Field;
  using Vec = sph::Vec<D>;

  SoilEvaluation(const Config<D>& config, const Kernel& kernel, sph::ParticleStore<D>& store, const Lists<D>& lists,
                 double dt, int threads, const physics::SoilWaterInterface* coupling,
                 const physics::SeepageCoupling* seepage, double time)
      : config_(config), kernel_(kernel), store_(store), lists_(lists), dt_(dt), time_(time), threads_(threads),
        coupling_(coupling), seepage_(seepage), support2_(std::pow(Kernel::support * config.h, 2)),
        x_(store.vec(Field::Position)), vp_(store.vec(Field::VelocityPred)), rp_(store.f64(Field::DensityPred)),
        sp_(store.f64(Field::StressPred)), pterm_(store.f32(Field::PressureTerm)), p_(store.f64(Field::Pressure)),
        porosity_(store.f64(Field::Porosity)), phase_(store.u8(Field::Phase)), body_(store.u8(Field::Body)),
        a_(store.vecf(Field::Acceleration)), drho_(store.f32(Field::DensityRate)), ds_(store.f64(Field::StressRate)),
        dep_(store.f64(Field::PlasticRate)),
        sgrad_(config.plan.soil_consistent_diffusion ? store.f64(Field::StressGradient) : nullptr),
        soil_soil_{kernel, support2_, viscosity(config), config.plan.soil_artificial_stress, kernel.w(config.dx),
                   config.soil.artificial_stress_exponent, &config.soil.materials, x_, vp_, rp_, sp_,
                   store.f64(Field::ArtificialStress), pterm_, sgrad_, body_},
        soil_wall_{kernel, support2_, viscosity(config), {0.01 * config.soil.c_max * config.soil.c_max, config.dx},
                   &config.soil.walls, seepage, x_, sp_, store.vec(Field::SoilWallVelocity),
                   store.vec(Field::WallNormal), p_, rp_, porosity_, body_},
        interface_{kernel, support2_, coupling, x_, vp_, rp_, pterm_,
                   coupling && config.plan.separation ? store.f32(Field::InterfaceShare) : nullptr},
        seepage_water_{kernel, support2_, dt, seepage, x_, vp_, rp_, p_, porosity_, store.f64(Field::DragRate)} {
    if (config.plan.soil_artificial_stress) artificial_stress(store.f64(Field::ArtificialStress));
  }

  void run() {
    if (sgrad_) stress_gradients();
    // One slide at a time, its law chosen once (physics/slide_material.hpp): a body without a
    // stress moves as one; the others gather from soil, walls and water.
    for (std::size_t b = 0; b < config_.soil.materials.size(); ++b) {
      const SoilMaterial& mat = config_.soil.materials[b];
      std::visit([&](const auto& law) { slide(law, mat, static_cast<std::uint8_t>(b)); }, mat.law);
    }
  }

 private:
  static physics::ArtificialViscosity viscosity(const Config<D>& config) { return {config.soil.alpha, 0.0, config.h}; }

  template <typename M>
  void slide(const M& law, const SoilMaterial& mat, std::uint8_t body) {
    if constexpr (physics::has_state<M>(Field::Stress)) {
      continuum(law, mat, body);
    } else {
      rigid(law, mat, body);
    }
  }

  void artificial_stress(double* art) {
    const double epsilon = config_.soil.artificial_stress_epsilon;
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::size_t i = 0; i < store_.size(); ++i) {
      if (phase_[i] == kSoilPhase) physics::artificial_stress<D>(&sp_[i * K], rp_[i], epsilon, &art[i * K]);
    }
  }

  // The consistent diffusion's renormalised stress gradients, from the same soil pairs.
  void stress_gradients() {
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
    for (std::size_t i = 0; i < store_.size(); ++i) {
      if (phase_[i] != kSoilPhase) continue;
      physics::RenormalisedGradient<D, K> grad;
      const double* si = &sp_[i * K];
      sph::for_each_within<D>(lists_.group(i, kListSoil), x_, x_[i], support2_,
                              [&](std::size_t j, const Vec& xij, double r2) {
                                double diff[K];
                                for (int c = 0; c < K; ++c) diff[c] = sp_[j * K + c] - si[c];
                                grad.add(xij, kernel_.grad_factor(std::sqrt(r2)),
                                         config_.soil.materials[body_[j]].mass / rp_[j], diff);
                              });
      const Eigen::Matrix<double, D, K> gradient = grad.solve();
      for (int c = 0; c < K; ++c) {
        for (int d = 0; d < D; ++d) sgrad_[(i * K + c) * D + d] = gradient(d, c);
      }
    }
  }

  // Soil particle i of a slide with law M, as its pair loops see it.
  template <typename M>
  interactions::SoilParticle<D> particle(std::size_t i, const SoilMaterial& mat) const {
    // The geostatic gradient the diffusion leaves alone: the buoyant unit weight under water.
    const bool submerged = coupling_ ? x_[i][sph::kVertical] < coupling_->level : (seepage_ && p_[i] > 0.0);
    const double rho_w = coupling_ ? coupling_->eos.rho0 : (seepage_ ? (1.0 - porosity_[i]) * seepage_->rho_w : 0.0);
    return {i,
            x_[i],
            vp_[i],
            rp_[i],
            1.0 / (rp_[i] * rp_[i]),
            pterm_[i],
            &sp_[i * K],
            &mat,
            {M::kSkeleton ? 2.0 * config_.soil.zeta * config_.h * mat.c_p : 0.0, config_.h},
            // The pore pressure loads a soil skeleton; a Bingham slide's stress is already total.
            M::kSkeleton ? coupling_ : nullptr,
            (mat.rho0 - (submerged ? rho_w : 0.0)) * config_.gravity.norm()};
  }

  // A slide whose law has a stress: every particle gathers from soil, walls and (coupled)
  // water, and its law turns the velocity gradient into the stress rate.
  template <typename M>
  void continuum(const M& law, const SoilMaterial& mat, std::uint8_t body) {
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
    for (std::size_t i = 0; i < store_.size(); ++i) {
      if (phase_[i] != kSoilPhase || body_[i] != body) continue;
      const interactions::SoilParticle<D> s = particle<M>(i, mat);
      interactions::SoilSums<D> sums;
      sums.acc = config_.gravity;
      soil_soil_.gather(s, lists_.group(i, kListSoil), sums);
      soil_wall_.gather(s, lists_.group(i, kListWall), sums);
      if (coupling_) interface_.gather(s, lists_.group(i, kListWater), sums.acc);
      if (seepage_) seepage_water_.gather(s, lists_.group(i, kListWater), sums.acc);
      Vec acc = sums.acc;
      // A Coulomb wall is a contact: it pushes and never pulls. A net pull (soil in tension at
      // the wall) is dropped and the soil may leave the wall; where it pushes, friction resists
      // the slip tangential to the push. The test is on the particle's sum, not pair by pair:
      // the pairs' shear parts cancel only between opposite neighbours.
      const double push = sums.f_coulomb.norm();
      if (push > 0.0 && sums.f_coulomb.dot(sums.normal) > 0.0) {
        acc += sums.f_coulomb;
        const Vec n_hat = sums.f_coulomb / push;
        acc += physics::coulomb_friction<D>(s.v - s.v.dot(n_hat) * n_hat, push, sums.mu, dt_);
      }
      a_[i] = acc.template cast<float>();
      drho_[i] = static_cast<float>(sums.rate);
      const physics::MaterialRate r = law.rates(physics::unpack_stress<D>(s.stress), physics::embed_gradient<D>(sums.grad_v));
      double* dsi = &ds_[i * K];
      physics::pack_stress<D>(r.stress_rate, dsi);
      if constexpr (M::kSkeleton) {
        for (int c = 0; c < K; ++c) dsi[c] += sums.diffusion_rate[c];
      }
      dep_[i] = r.plastic_rate;
    }
  }

  // A rigid slide moves as one body: no stress, no density change; prescribed, it takes its
  // keyframes' acceleration, which feeds the water's p̂ on it (moving wall); sliding freely,
  // only the water's reaction here, the body's gravity and wall contact coming with the sum
  // over its particles (rigid_body_contact.hpp).
  void rigid(const physics::RigidSlide& law, const SoilMaterial& mat, std::uint8_t body) {
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
    for (std::size_t i = 0; i < store_.size(); ++i) {
      if (phase_[i] != kSoilPhase || body_[i] != body) continue;
      drho_[i] = 0.0;
      for (int c = 0; c < K; ++c) ds_[i * K + c] = 0.0;
      dep_[i] = 0.0;
      if (!law.free_sliding) {
        a_[i] = law.motion.acceleration(time_).template head<D>().template cast<float>();
        continue;
      }
      Vec acc = Vec::Zero();
      if (coupling_) interface_.gather(particle<physics::RigidSlide>(i, mat), lists_.group(i, kListWater), acc);
      a_[i] = acc.template cast<float>();
    }
  }

  const Config<D>& config_;
  const Kernel& kernel_;
  sph::ParticleStore<D>& store_;
  const Lists<D>& lists_;
  double dt_, time_;
  int threads_;
  const physics::SoilWaterInterface* coupling_;
  const physics::SeepageCoupling* seepage_;
  double support2_;
  const Vec* x_;
  const Vec* vp_;
  const double* rp_;
  const double* sp_;
  const float* pterm_;
  const double* p_;
  const double* porosity_;
  const std::uint8_t* phase_;
  const std::uint8_t* body_;
  sph::VecF<D>* a_;
  float* drho_;
  double* ds_;
  double* dep_;
  double* sgrad_;
  interactions::SoilSoil<D, Kernel> soil_soil_;
  interactions::SoilWall<D, Kernel> soil_wall_;
  interactions::SoilWaterInterface<D, Kernel> interface_;
  interactions::SoilWaterSeepage<D, Kernel> seepage_water_;
};

// One slide's half kick of the state its law keeps (physics/slide_material.hpp): σ ←
// update(σ, σ̇, ½Δt, ρ) (the return mapping follows a Drucker–Prager update; a Bingham fluid's
// σ = τ − p(ρ) I) and the accumulated plastic strain; on the opening kick also the predicted
// stress for the evaluation, at the predicted density. A law without state is left alone.
template <int D, typename M>
void kick_slide_state(const M& law, std::uint8_t slide, sph::ParticleStore<D>& store, double half, bool opening,
                      int threads) {
  using sph::Field;
  constexpr int K = physics::kStressComponents<D>;
  constexpr bool kStress = physics::has_state<M>(Field::Stress);
  constexpr bool kPlastic = physics::has_state<M>(Field::PlasticStrain);
  if constexpr (kStress || kPlastic) {
    const std::size_t n = store.size();
    double* stress = store.f64(Field::Stress);
    double* pred = store.f64(Field::StressPred);
    const double* rate = store.f64(Field::StressRate);
    double* ep = store.f64(Field::PlasticStrain);
    const double* ep_rate = store.f64(Field::PlasticRate);
    const double* rho = store.f64(Field::Density);
    const double* rp = store.f64(Field::DensityPred);
    const std::uint8_t* phase = store.u8(Field::Phase);
    const std::uint8_t* body = store.u8(Field::Body);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoilPhase || body[i] != slide) continue;
      if constexpr (kStress) {
        const physics::Tensor3 rate_i = physics::unpack_stress<D>(&rate[i * K]);
        physics::pack_stress<D>(law.update(physics::unpack_stress<D>(&stress[i * K]), rate_i, half, rho[i]), &stress[i * K]);
        if (opening) {
          physics::pack_stress<D>(law.update(physics::unpack_stress<D>(&stress[i * K]), rate_i, half, rp[i]), &pred[i * K]);
        }
      }
      if constexpr (kPlastic) ep[i] += half * ep_rate[i];
    }
  }
}

}  // namespace landslide::sim

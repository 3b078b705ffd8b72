#pragma once
// The soil half of an evaluation (Bui et al. 2008; MODEL.md §1.3, §1.5), used by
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
// Each particle writes only its own rates (gather, no atomics), so results do not depend on
// the thread count.
#include <omp.h>

#include <cmath>

#include "physics/artificial_stress.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/bingham_fluid.hpp"
#include "physics/continuity.hpp"
#include "physics/drucker_prager.hpp"
#include "physics/jaumann_rate.hpp"
#include "physics/soil_wall_contact.hpp"
#include "physics/seepage_coupling.hpp"
#include "physics/soil_water_coupling.hpp"
#include "physics/renormalised_gradient.hpp"
#include "physics/rigid_slide.hpp"
#include "physics/slide_material.hpp"
#include "physics/stress_diffusion.hpp"
#include "physics/wall_repulsion.hpp"
#include "scene/particle_layout.hpp"
#include "sim/config.hpp"
#include "sph/cell_grid.hpp"
#include "sph/particle_store.hpp"

namespace landslide::sim {

inline constexpr std::uint8_t kSoilPhase = static_cast<std::uint8_t>(scene::Phase::Soil);
inline constexpr std::uint8_t kWallPhase = static_cast<std::uint8_t>(scene::Phase::Wall);
inline constexpr std::uint8_t kWaterPhase = static_cast<std::uint8_t>(scene::Phase::Water);

template <int D, typename Kernel>
void soil_wall_extrapolation(const Config<D>& config, const Kernel& kernel, sph::ParticleStore<D>& store,
                             const sph::CellGrid<D>& grid, int threads) {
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
    const Vec<D> xi = x[i];
    grid.for_each_neighbour(i, [&](std::size_t j) {
      if (phase[j] != kSoilPhase) return;
      const Vec<D> xij = xi - x[j];
      const double r2 = xij.squaredNorm();
      if (r2 >= support2) return;
      sums.add(kernel.w(std::sqrt(r2)), &sp[j * K], rp[j], xij, vp[j]);
    });
    sums.stress(config.gravity, &sp[i * K]);
    vw[i] = sums.no_slip_velocity();
  }
}

template <int D, typename Kernel>
void soil_rates(const Config<D>& config, const Kernel& kernel, sph::ParticleStore<D>& store,
                const sph::CellGrid<D>& grid, double dt, int threads,
                const physics::SoilWaterInterface* coupling, const physics::SeepageCoupling* seepage, double time) {
  using sph::Field;
  using sph::Vec;
  using Grad = Eigen::Matrix<double, D, D>;
  constexpr int K = physics::kStressComponents<D>;
  const std::size_t n = store.size();
  const Vec<D>* x = store.vec(Field::Position);
  const Vec<D>* vp = store.vec(Field::VelocityPred);
  const double* rp = store.f64(Field::DensityPred);
  const double* sp = store.f64(Field::StressPred);
  const float* pterm = store.f32(Field::PressureTerm);
  const double* p = store.f64(Field::Pressure);
  const double* porosity = store.f64(Field::Porosity);
  const double* drag = store.f64(Field::DragRate);
  const Vec<D>* vw = store.vec(Field::SoilWallVelocity);
  const Vec<D>* wall_normal = store.vec(Field::WallNormal);
  sph::VecF<D>* a = store.vecf(Field::Acceleration);
  float* drho = store.f32(Field::DensityRate);
  double* ds = store.f64(Field::StressRate);
  double* dep = store.f64(Field::PlasticRate);
  const std::uint8_t* phase = store.u8(Field::Phase);
  const std::uint8_t* body = store.u8(Field::Body);
  const float* share = coupling && config.plan.separation ? store.f32(Field::InterfaceShare) : nullptr;
  const SoilModel& soil = config.soil;
  const double h = config.h;
  const double support2 = std::pow(Kernel::support * h, 2);
  const Vec<D> g = config.gravity;
  const double g_norm = g.norm();
  const physics::ArtificialViscosity av{soil.alpha, 0.0, h};
  const physics::WallRepulsion repulsion{0.01 * soil.c_max * soil.c_max, config.dx};
  double* art = store.f64(Field::ArtificialStress);
  const bool artificial = config.plan.soil_artificial_stress;
  const double w_dp = kernel.w(config.dx);
  if (artificial) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] == kSoilPhase) physics::artificial_stress<D>(&sp[i * K], rp[i], soil.artificial_stress_epsilon, &art[i * K]);
    }
  }

  // The consistent diffusion's renormalised stress gradients, from the same soil pairs.
  double* sgrad = config.plan.soil_consistent_diffusion ? store.f64(Field::StressGradient) : nullptr;
  if (sgrad) {
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoilPhase) continue;
      physics::RenormalisedGradient<D, K> grad;
      const double* si = &sp[i * K];
      grid.for_each_within(i, x, support2, [&](std::size_t j, double r2) {
        if (j == i || phase[j] != kSoilPhase) return;
        double diff[K];
        for (int c = 0; c < K; ++c) diff[c] = sp[j * K + c] - si[c];
        grad.add(x[i] - x[j], kernel.grad_factor(std::sqrt(r2)), soil.materials[body[j]].mass / rp[j], diff);
      });
      const Eigen::Matrix<double, D, K> gradient = grad.solve();
      for (int c = 0; c < K; ++c) {
        for (int d = 0; d < D; ++d) sgrad[(i * K + c) * D + d] = gradient(d, c);
      }
    }
  }

  // A slide whose law has a stress: every particle gathers from soil, walls and (coupled)
  // water, and its law turns the velocity gradient into the stress rate.
  auto continuum_rates = [&]<typename M>(const M& law, const SoilMaterial& mat, std::uint8_t slide) {
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoilPhase || body[i] != slide) continue;
      const physics::StressDiffusion<D> diffusion{M::kSkeleton ? 2.0 * soil.zeta * h * mat.c_p : 0.0, h};
      // The pore pressure loads a soil skeleton; a Bingham slide's stress is already total.
      const physics::SoilWaterInterface* pore = M::kSkeleton ? coupling : nullptr;
      // The geostatic gradient the diffusion leaves alone: the buoyant unit weight under water.
      const bool submerged = coupling ? x[i][sph::kVertical] < coupling->level : (seepage && p[i] > 0.0);
      const double rho_w = coupling ? coupling->eos.rho0 : (seepage ? (1.0 - porosity[i]) * seepage->rho_w : 0.0);
      const double unit_weight = (mat.rho0 - (submerged ? rho_w : 0.0)) * g_norm;
      const Vec<D> xi = x[i];
      const Vec<D> vi = vp[i];
      const double rhoi = rp[i];
      const double inv_rho2_i = 1.0 / (rhoi * rhoi);
      const double* si = &sp[i * K];
      Vec<D> acc = g;
      double rate = 0.0;
      Grad grad_v = Grad::Zero();
      double diffusion_rate[K] = {};
      Vec<D> f_coulomb = Vec<D>::Zero();  // Σ of the Coulomb walls' normal pushes
      Vec<D> normal = Vec<D>::Zero();     // Σ of the neighbouring wall particles' normals
      double mu = 0.0;
      grid.for_each_within(i, x, support2, [&](std::size_t j, double r2) {
        const std::uint8_t pj = phase[j];
        if (pj != kSoilPhase && pj != kWallPhase && !((coupling || seepage) && pj == kWaterPhase)) return;
        const Vec<D> xij = xi - x[j];
        const double r = std::sqrt(r2);
        const double f = kernel.grad_factor(r);
        if (pj == kWaterPhase && seepage) {
          // The reaction of the water's p∇n pull and drag (seepage_coupling.hpp): water j is
          // accelerated by pf x_ji + df v_ji, so this particle by −(m_w/mₛ) times that. Summed
          // over the water around it, the pull's reaction is the skeleton's −(1 − n)∇p.
          const Vec<D> vij = vi - vp[j];
          const double vol_i = mat.mass / rhoi;
          const double pf = seepage->pressure_factor(p[j], rp[j], porosity[i], vol_i, f);
          const double beta = seepage->beta(mat.seepage, porosity[i], vij.norm());
          const double relax = physics::SeepageCoupling::relaxation(dt * (drag[i] + drag[j]));
          const double df = physics::SeepageCoupling::drag_factor(beta, vol_i, kernel.w(r), rp[j], relax);
          acc += (seepage->water_mass / mat.mass) * (pf * xij + df * vij);
          return;
        }
        if (pj == kWaterPhase) {
          // The reaction of the water's acceleration x_ji · factor, on the soil's mass.
          const double gate = share ? physics::SoilWaterInterface::separation_gate(share[j], share[i]) : 0.0;
          const double factor = coupling->water_factor(pterm[j], pterm[i], rp[j], (vi - vp[j]).dot(xij), r2, r, f, gate);
          acc += (coupling->water_mass / mat.mass * factor) * xij;
          return;
        }
        const Vec<D> grad_w = f * xij;
        const double* sj = &sp[j * K];
        if (pj == kSoilPhase) {
          const SoilMaterial& mj = soil.materials[body[j]];
          const double rhoj = rp[j];
          const double vol_j = mj.mass / rhoj;
          const Vec<D> vij = vi - vp[j];
          acc += mj.mass * (physics::stress_dot<D>(si, grad_w) * inv_rho2_i +
                            physics::stress_dot<D>(sj, grad_w) * (1.0 / (rhoj * rhoj)));
          acc -= (mj.mass * av.pi(vij.dot(xij), r2, 0.5 * (mat.c_p + mj.c_p), 0.5 * (rhoi + rhoj))) * grad_w;
          if (artificial) {
            const double fn = physics::artificial_stress_factor(kernel.w(r), w_dp, soil.artificial_stress_exponent);
            acc += (mj.mass * fn) * (physics::stress_dot<D>(&art[i * K], grad_w) + physics::stress_dot<D>(&art[j * K], grad_w));
          }
          rate += physics::continuity_rate<D>(mj.mass, vij, grad_w);
          grad_v -= vol_j * vij * grad_w.transpose();
          if (pore) acc += pore->pore_factor(pterm[i], pterm[j], f, mat.mass) * xij;
          if (diffusion.coefficient > 0.0 && sgrad) {
            diffusion.add_consistent(diffusion_rate, si, sj, &sgrad[i * K * D], &sgrad[j * K * D], xij, f, r, vol_j);
          } else if (diffusion.coefficient > 0.0) {
            const double geo = unit_weight * (xi[sph::kVertical] - x[j][sph::kVertical]);
            diffusion.add(diffusion_rate, si, sj, geo, mat.k0, f, r, vol_j);
          }
          return;
        }
        // A wall particle: it stands in for soil of this particle's own mass and density.
        const SoilWallContact& contact = soil.walls[body[j]];
        const double m = mat.mass;
        const Vec<D> fw = m * inv_rho2_i * (physics::stress_dot<D>(si, grad_w) + physics::stress_dot<D>(sj, grad_w));
        const Vec<D>& nj = wall_normal[j];
        normal += nj;
        rate += physics::continuity_rate<D>(m, vi, grad_w);  // the wall itself is at rest
        acc += repulsion.factor(r) * xij;
        if (pore) acc += pore->pore_factor(pterm[i], pore->pore_term(x[j][sph::kVertical]), f, m) * xij;
        // The wall stands in for the pore water it cuts off, as if it pulled like water (at its
        // Adami pressure), so that the pull's reactions keep their full kernel support.
        if (seepage) {
          acc += (seepage->water_mass / m * seepage->pressure_factor(p[j], rp[j], porosity[i], m / rhoi, f)) * xij;
        }
        const Vec<D> vij = vi - vw[j];
        if (contact.contact == scene::WallContact::NoSlip) {
          // No-slip: the mirrored velocity enters the velocity gradient and the viscosity whole
          // (as for water on a no-slip wall).
          acc += fw - (m * av.pi(vij.dot(xij), r2, mat.c_p, rhoi)) * grad_w;
          grad_v -= (m / rhoi) * vij * grad_w.transpose();
          return;
        }
        // Free-slip and Coulomb: the wall pushes along its normal and resists only approach, so
        // sliding over the wall's particles is neither lifted nor dragged by the viscosity.
        const Vec<D> v_normal = vij.dot(nj) * nj;
        acc -= (m * av.pi(v_normal.dot(xij), r2, mat.c_p, rhoi)) * grad_w;
        const Vec<D> push = fw.dot(nj) * nj;
        grad_v -= (m / rhoi) * v_normal * grad_w.transpose();
        if (contact.contact == scene::WallContact::Coulomb) {
          f_coulomb += push;
          mu = std::max(mu, contact.mu);
        } else {
          acc += push;
        }
      });
      // A Coulomb wall is a contact: it pushes and never pulls. A net pull (soil in tension at
      // the wall) is dropped and the soil may leave the wall; where it pushes, friction resists
      // the slip tangential to the push. The test is on the particle's sum, not pair by pair:
      // the pairs' shear parts cancel only between opposite neighbours.
      const double push = f_coulomb.norm();
      if (push > 0.0 && f_coulomb.dot(normal) > 0.0) {
        acc += f_coulomb;
        const Vec<D> n_hat = f_coulomb / push;
        acc += physics::coulomb_friction<D>(vi - vi.dot(n_hat) * n_hat, push, mu, dt);
      }
      a[i] = acc.template cast<float>();
      drho[i] = static_cast<float>(rate);


      const physics::MaterialRate r = law.rates(physics::unpack_stress<D>(si), physics::embed_gradient<D>(grad_v));
      double* dsi = &ds[i * K];
      physics::pack_stress<D>(r.stress_rate, dsi);
      if constexpr (M::kSkeleton) {
        for (int c = 0; c < K; ++c) dsi[c] += diffusion_rate[c];
      }
      dep[i] = r.plastic_rate;
    }
  };

  // A rigid slide moves as one body: no stress, no density change; prescribed, it takes its
  // keyframes' acceleration, which feeds the water's p̂ on it (moving wall); sliding freely,
  // only the water's reaction here, the body's gravity and wall contact coming with the sum
  // over its particles (rigid_body_contact.hpp).
  auto rigid_rates = [&](const physics::RigidSlide& rigid, const SoilMaterial& mat, std::uint8_t slide) {
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kSoilPhase || body[i] != slide) continue;
      drho[i] = 0.0;
      for (int c = 0; c < K; ++c) ds[i * K + c] = 0.0;
      dep[i] = 0.0;
      if (!rigid.free_sliding) {
        a[i] = rigid.motion.acceleration(time).template head<D>().template cast<float>();
        continue;
      }
      Vec<D> acc = Vec<D>::Zero();
      if (coupling) {
        grid.for_each_neighbour(i, [&](std::size_t j) {
          if (phase[j] != kWaterPhase) return;
          const Vec<D> xij = x[i] - x[j];
          const double r2 = xij.squaredNorm();
          if (r2 >= support2) return;
          const double r = std::sqrt(r2);
          const double gate = share ? physics::SoilWaterInterface::separation_gate(share[j], share[i]) : 0.0;
          const double factor = coupling->water_factor(pterm[j], pterm[i], rp[j], (vp[i] - vp[j]).dot(xij), r2, r,
                                                       kernel.grad_factor(r), gate);
          acc += (coupling->water_mass / mat.mass * factor) * xij;
        });
      }
      a[i] = acc.template cast<float>();
    }
  };

  // One slide at a time, its law chosen once (physics/slide_material.hpp): a body without a
  // stress moves as one; the others gather from soil, walls and water.
  for (std::size_t b = 0; b < soil.materials.size(); ++b) {
    const SoilMaterial& mat = soil.materials[b];
    const auto slide = static_cast<std::uint8_t>(b);
    std::visit(
        [&]<typename M>(const M& law) {
          if constexpr (physics::has_state<M>(Field::Stress)) {
            continuum_rates(law, mat, slide);
          } else {
            rigid_rates(law, mat, slide);
          }
        },
        mat.law);
  }
}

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

#pragma once
// Soil–soil: what a soil particle i gathers from the soil particles j within its support
// (Bui et al. 2008, Int. J. Numer. Anal. Meth. Geomech. 32:1537; docs/physics.md §1.3, §1.5):
//   dvᵢ/dt ⊃ Σⱼ mⱼ (σᵢ/ρᵢ² + σⱼ/ρⱼ² − Πᵢⱼ I + fⁿᵢⱼ (Rᵢ + Rⱼ))·∇ᵢWᵢⱼ
//            artificial_viscosity.hpp (α_Π, β = 0), artificial_stress.hpp (Rᵢ, fⁿᵢⱼ = (Wᵢⱼ/W(Δx))ⁿ)
//          ⊃ the pore pressure's push on a skeleton (interface coupling, soil_water_coupling.hpp)
//   dρᵢ/dt ⊃ Σⱼ mⱼ vᵢⱼ·∇ᵢWᵢⱼ                              continuity.hpp
//   Lᵢ     ⊃ −Σⱼ Vⱼ vᵢⱼ ⊗ ∇ᵢWᵢⱼ                            the velocity gradient the slide's law reads
//   σ̇ᵢ    ⊃ the stress diffusion (stress_diffusion.hpp), plain or consistent
// with ∇ᵢWᵢⱼ = F(r) xᵢⱼ. Reads: position, predicted velocity, density and stress, the
// artificial stress, the pore pressure term, the renormalised stress gradients (consistent
// diffusion), the body. Writes: only its sums.
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "physics/artificial_stress.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/drucker_prager.hpp"
#include "physics/soil_water_coupling.hpp"
#include "physics/stress_diffusion.hpp"
#include "sim/config.hpp"
#include "sph/neighbour_lists.hpp"
#include "sph/vec.hpp"

namespace landslide::interactions {

// The sums a soil particle gathers: acceleration, density rate, velocity gradient, the stress
// diffusion's rate, and, from Coulomb walls, their pushes, normals and friction coefficient.
template <int D>
struct SoilSums {
  static constexpr int K = physics::kStressComponents<D>;
  sph::Vec<D> acc = sph::Vec<D>::Zero();
  double rate = 0.0;
  Eigen::Matrix<double, D, D> grad_v = Eigen::Matrix<double, D, D>::Zero();
  double diffusion_rate[K] = {};
  sph::Vec<D> f_coulomb = sph::Vec<D>::Zero();  // Σ of the Coulomb walls' normal pushes
  sph::Vec<D> normal = sph::Vec<D>::Zero();     // Σ of the neighbouring wall particles' normals
  double mu = 0.0;
};

// Soil particle i as its pair loops see it: its state, its slide, and the terms its law takes.
template <int D>
struct SoilParticle {
  std::size_t i;
  sph::Vec<D> x, v;
  double rho, inv_rho2;
  float pterm;                               // p/ρ² (interface coupling: the pore pressure term)
  const double* stress;                      // σᵢ, packed
  const sim::SoilMaterial* mat;
  physics::StressDiffusion<D> diffusion;     // coefficient 0: none (a Bingham slide)
  const physics::SoilWaterInterface* pore;   // the pore pressure on a skeleton, or none
  double unit_weight;                        // the geostatic gradient the plain diffusion leaves alone
};

template <int D, typename Kernel>
struct SoilSoil {
  static constexpr int K = physics::kStressComponents<D>;
  Kernel kernel;
  double support2;
  physics::ArtificialViscosity av;
  bool artificial;
  double w_dp, artificial_exponent;  // W(Δx) and n of the artificial stress
  const std::vector<sim::SoilMaterial>* materials;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const double* stress;
  const double* art;     // artificial stress only
  const float* pterm;    // the pore pressure term (interface coupling)
  const double* sgrad;   // consistent diffusion only
  const std::uint8_t* body;

  void gather(const SoilParticle<D>& p, sph::Partners partners, SoilSums<D>& out) const {
    const sim::SoilMaterial& mat = *p.mat;
    const std::size_t i = p.i;
    const double* si = p.stress;
    SoilSums<D> sum = out;  // a local: the arrays read cannot alias it
    // The loop is written out, not sph::for_each_within: this body is too large for the
    // compiler to inline a lambda of it, and a call per pair costs a sixth of the run.
    for (const std::int32_t k : partners) {
      const auto j = static_cast<std::size_t>(k);
      const sph::Vec<D> xij = p.x - x[j];
      const double r2 = xij.squaredNorm();
      if (r2 >= support2) continue;
      const double r = std::sqrt(r2);
      const double f = kernel.grad_factor(r);
      const sph::Vec<D> grad_w = f * xij;
      const double* sj = &stress[j * K];
      const sim::SoilMaterial& mj = (*materials)[body[j]];
      const double rhoj = rho[j];
      const double vol_j = mj.mass / rhoj;
      const sph::Vec<D> vij = p.v - v[j];
      sum.acc += mj.mass * (physics::stress_dot<D>(si, grad_w) * p.inv_rho2 +
                            physics::stress_dot<D>(sj, grad_w) * (1.0 / (rhoj * rhoj)));
      sum.acc -= (mj.mass * av.pi(vij.dot(xij), r2, 0.5 * (mat.c_p + mj.c_p), 0.5 * (p.rho + rhoj))) * grad_w;
      if (artificial) {
        const double fn = physics::artificial_stress_factor(kernel.w(r), w_dp, artificial_exponent);
        sum.acc += (mj.mass * fn) * (physics::stress_dot<D>(&art[i * K], grad_w) + physics::stress_dot<D>(&art[j * K], grad_w));
      }
      sum.rate += physics::continuity_rate<D>(mj.mass, vij, grad_w);
      sum.grad_v -= vol_j * vij * grad_w.transpose();
      if (p.pore) sum.acc += p.pore->pore_factor(p.pterm, pterm[j], f, mat.mass) * xij;
      if (p.diffusion.coefficient > 0.0 && sgrad) {
        p.diffusion.add_consistent(sum.diffusion_rate, si, sj, &sgrad[i * K * D], &sgrad[j * K * D], xij, f, r, vol_j);
      } else if (p.diffusion.coefficient > 0.0) {
        const double geo = p.unit_weight * (p.x[sph::kVertical] - x[j][sph::kVertical]);
        p.diffusion.add(sum.diffusion_rate, si, sj, geo, mat.k0, f, r, vol_j);
      }
    }
    out = sum;
  }
};

}  // namespace landslide::interactions

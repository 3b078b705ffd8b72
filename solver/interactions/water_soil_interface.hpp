#pragma once
// Water–soil under the interface coupling: what a water particle i gathers from the soil
// particles j within its support, the slide standing in as a wall that moves with it
// (soil_water_coupling.hpp has the model and its sources):
//   dvᵢ/dt ⊃ Σⱼ F_{w←s}/m_w = Σⱼ [−m_w (p_w/ρ_w² + p̂ₛ/ρ̂ₛ² + Π_ws + separation) ∇ᵢW + R(r) xᵢⱼ]
//   dρᵢ/dt ⊃ Σⱼ m_w (vᵢ − vⱼ)·∇ᵢWᵢⱼ                        the slide as a moving boundary
//   δvᵢ    ⊃ Σⱼ −ε Vⱼ Wᵢⱼ vᵢⱼ                               water beside a slide drifts with it
// Reads: position, predicted velocity and density, the pressure term p/ρ² (the soil's p̂ₛ/ρ̂ₛ²),
// the soil's body, and with the separation each side's share of the other phase.
// Writes: its sums, and the kernel sum over soil (the water's share for the next evaluation).
#include <cstdint>
#include <vector>

#include "interactions/water_water.hpp"
#include "physics/continuity.hpp"
#include "physics/soil_water_coupling.hpp"
#include "physics/xsph.hpp"
#include "sim/config.hpp"
#include "sph/neighbour_lists.hpp"
#include "sph/vec.hpp"

namespace landslide::interactions {

template <int D, typename Kernel>
struct WaterSoilInterface {
  Kernel kernel;
  double support2;
  double m, xsph_epsilon;
  bool separate, xsph;
  const physics::SoilWaterInterface* coupling;
  const std::vector<sim::SoilMaterial>* materials;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const float* pterm;
  const std::uint8_t* body;
  const float* share;  // separation only

  // Returns Σⱼ Wᵢⱼ over the soil partners when the separation or XSPH needs it (else 0).
  double gather(std::size_t i, const std::int32_t* first, const std::int32_t* last, WaterSums<D>& out) const {
    const sph::Vec<D> xi = x[i], vi = v[i];
    const double rho_i = rho[i], pt_i = pterm[i];
    double w_soil = 0.0;
    sph::for_each_within<D>({first, last}, x, xi, support2, [&](std::size_t j, const sph::Vec<D>& xij, double r2) {
      const double r = std::sqrt(r2);
      const double f = kernel.grad_factor(r);
      const sph::Vec<D> vij = vi - v[j];
      const double w_ij = separate || xsph ? kernel.w(r) : 0.0;
      double gate = 0.0;
      if (separate) {
        w_soil += w_ij;
        gate = physics::SoilWaterInterface::separation_gate(share[i], share[j]);
      }
      out.acc += coupling->water_factor(pt_i, pterm[j], rho_i, vij.dot(xij), r2, r, f, gate) * xij;
      out.rate += physics::continuity_rate<D>(m, vij, xij) * f;
      if (xsph) out.drift += physics::xsph_velocity<D>(xsph_epsilon, (*materials)[body[j]].mass / rho[j], w_ij, vij);
    });
    return w_soil;
  }
};

}  // namespace landslide::interactions

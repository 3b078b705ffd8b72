#pragma once
// Soil–water: the reaction a soil particle i gathers from the water particles j within its
// support, the opposite of what each water particle takes from it (Newton's third law, in the
// gather form: every particle writes only its own rates).
//   interface coupling (soil_water_coupling.hpp; water_soil_interface.hpp is the water's side):
//     dvᵢ/dt ⊃ Σⱼ (m_w/mᵢ) Φⱼᵢ xᵢⱼ,  Φⱼᵢ the factor of the water's acceleration along xⱼᵢ
//   seepage coupling (seepage_coupling.hpp; water_soil_seepage.hpp is the water's side):
//     dvᵢ/dt ⊃ Σⱼ (m_w/mᵢ) (pfⱼᵢ xᵢⱼ + dfⱼᵢ vᵢⱼ),  the p∇n pull and the drag on water j, reversed;
//     summed over the water around i, the pull's reactions are the skeleton's −(1 − n)∇p.
// The soil's continuity, velocity gradient and stress see soil and walls only.
// Reads: position, predicted velocity and density, the pressure term (interface) or the
// pressure, porosity and drag rates (seepage), the separation's shares. Writes: only its sums.
#include <cstdint>

#include "interactions/soil_soil.hpp"
#include "physics/seepage_coupling.hpp"
#include "physics/soil_water_coupling.hpp"
#include "sph/neighbour_lists.hpp"

namespace landslide::interactions {

template <int D, typename Kernel>
struct SoilWaterInterface {
  Kernel kernel;
  double support2;
  const physics::SoilWaterInterface* coupling;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const float* pterm;
  const float* share;  // separation only

  void gather(const SoilParticle<D>& s, sph::Partners partners, sph::Vec<D>& out) const {
    sph::Vec<D> acc = out;  // a local: the arrays read cannot alias it
    const double scale = coupling->water_mass / s.mat->mass;
    sph::for_each_within<D>(partners, x, s.x, support2, [&](std::size_t j, const sph::Vec<D>& xij, double r2) {
      const double r = std::sqrt(r2);
      const double gate = share ? physics::SoilWaterInterface::separation_gate(share[j], share[s.i]) : 0.0;
      const double factor = coupling->water_factor(pterm[j], s.pterm, rho[j], (s.v - v[j]).dot(xij), r2, r,
                                                   kernel.grad_factor(r), gate);
      acc += (scale * factor) * xij;
    });
    out = acc;
  }
};

template <int D, typename Kernel>
struct SoilWaterSeepage {
  Kernel kernel;
  double support2;
  double dt;
  const physics::SeepageCoupling* seepage;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const double* p;
  const double* porosity;
  const double* drag;

  void gather(const SoilParticle<D>& s, sph::Partners partners, sph::Vec<D>& out) const {
    sph::Vec<D> acc = out;  // a local: the arrays read cannot alias it
    const sim::SoilMaterial& mat = *s.mat;
    const std::size_t i = s.i;
    const double vol_i = mat.mass / s.rho;
    const double scale = seepage->water_mass / mat.mass;
    sph::for_each_within<D>(partners, x, s.x, support2, [&](std::size_t j, const sph::Vec<D>& xij, double r2) {
      const double r = std::sqrt(r2);
      const sph::Vec<D> vij = s.v - v[j];
      const double pf = seepage->pressure_factor(p[j], rho[j], porosity[i], vol_i, kernel.grad_factor(r));
      const double beta = seepage->beta(mat.seepage, porosity[i], vij.norm());
      const double relax = physics::SeepageCoupling::relaxation(dt * (drag[i] + drag[j]));
      const double df = physics::SeepageCoupling::drag_factor(beta, vol_i, kernel.w(r), rho[j], relax);
      acc += scale * (pf * xij + df * vij);
    });
    out = acc;
  }
};

}  // namespace landslide::interactions

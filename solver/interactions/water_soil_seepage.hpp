#pragma once
// Water–soil under the seepage coupling: what a water particle i gathers from the soil
// particles j within its support (seepage_coupling.hpp has the model and its sources):
//   dvᵢ/dt ⊃ Σⱼ −m (pᵢ/ρ̄ᵢ)(1 − nⱼ) Vⱼ ∇ᵢWᵢⱼ / m          the pore pressure's pull, p ∇n
//            − Σⱼ (Vⱼ/ρ̄ᵢ) βᵢⱼ (vᵢ − vⱼ) Wᵢⱼ · relax       the drag, relaxed over the step
// The soil takes no part in the water's continuity. Reads: position, predicted velocity and
// (partial) density, the water's pressure, the soil's porosity and body, both sides' drag
// rates. Writes: only its sums.
#include <cstdint>
#include <vector>

#include "interactions/water_water.hpp"
#include "physics/seepage_coupling.hpp"
#include "sim/config.hpp"
#include "sph/neighbour_lists.hpp"
#include "sph/vec.hpp"

namespace landslide::interactions {

template <int D, typename Kernel>
struct WaterSoilSeepage {
  Kernel kernel;
  double support2;
  double dt;
  const physics::SeepageCoupling* seepage;
  const std::vector<sim::SoilMaterial>* materials;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const double* p;
  const double* porosity;
  const double* drag;
  const std::uint8_t* body;

  void gather(std::size_t i, const std::int32_t* first, const std::int32_t* last, WaterSums<D>& out) const {
    const sph::Vec<D> xi = x[i], vi = v[i];
    const double rho_i = rho[i];
    sph::for_each_within<D>({first, last}, x, xi, support2, [&](std::size_t j, const sph::Vec<D>& xij, double r2) {
      const double r = std::sqrt(r2);
      const sph::Vec<D> vij = vi - v[j];
      const sim::SoilMaterial& mat = (*materials)[body[j]];
      const double vol_s = mat.mass / rho[j];
      out.acc += seepage->pressure_factor(p[i], rho_i, porosity[j], vol_s, kernel.grad_factor(r)) * xij;
      const double beta = seepage->beta(mat.seepage, porosity[j], vij.norm());
      const double relax = physics::SeepageCoupling::relaxation(dt * (drag[i] + drag[j]));
      out.acc += physics::SeepageCoupling::drag_factor(beta, vol_s, kernel.w(r), rho_i, relax) * vij;
    });
  }
};

}  // namespace landslide::interactions

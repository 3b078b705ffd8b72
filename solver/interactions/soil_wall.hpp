#pragma once
// Soil–wall: what a soil particle i gathers from the wall particles j within its support. A
// wall particle stands in for soil of i's own mass and density, carrying the stress and the
// no-slip velocity extrapolated from the soil (soil_wall_contact.hpp):
//   dvᵢ/dt ⊃ Σⱼ m (σᵢ + σⱼ)/ρᵢ²·∇ᵢWᵢⱼ − m Πᵢⱼ ∇ᵢWᵢⱼ + R(r) xᵢⱼ     wall_repulsion.hpp
//            no-slip: the whole pair term, Πᵢⱼ against the wall's velocity;
//            free-slip and Coulomb: only the push along the wall's normal nⱼ, Πᵢⱼ against the
//            normal approach; a Coulomb wall's pushes are summed (SoilSums::f_coulomb) for the
//            contact and its friction, which act on the particle's sum (SoilEvaluation)
//   dρᵢ/dt ⊃ Σⱼ m vᵢ·∇ᵢWᵢⱼ                                           the wall at rest
//   Lᵢ     ⊃ −Σⱼ (m/ρᵢ) vᵢⱼ ⊗ ∇ᵢWᵢⱼ       (free-slip, Coulomb: the normal part of vᵢⱼ only)
// and, coupled to water, the pore pressure on the skeleton at the wall's hydrostatic pore
// term (interface, soil_water_coupling.hpp), or the wall standing in for the pore water it cuts
// off, pulling like water at its Adami pressure (seepage, seepage_coupling.hpp), so that the
// pull's reactions keep their full kernel support.
// Reads: position, predicted stress, the walls' extrapolated velocity, pressure and density,
// normals and contact. Writes: only its sums.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "interactions/soil_soil.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/seepage_coupling.hpp"
#include "physics/wall_repulsion.hpp"
#include "sim/config.hpp"
#include "sph/neighbour_lists.hpp"

namespace landslide::interactions {

template <int D, typename Kernel>
struct SoilWall {
  static constexpr int K = physics::kStressComponents<D>;
  Kernel kernel;
  double support2;
  physics::ArtificialViscosity av;
  physics::WallRepulsion repulsion;
  const std::vector<sim::SoilWallContact>* walls;  // per wall body
  const physics::SeepageCoupling* seepage;          // seepage coupling only
  const sph::Vec<D>* x;
  const double* stress;
  const sph::Vec<D>* wall_velocity;
  const sph::Vec<D>* normal;
  const double* p;
  const double* rho;
  const double* porosity;  // seepage coupling only
  const std::uint8_t* body;

  void gather(const SoilParticle<D>& s, sph::Partners partners, SoilSums<D>& out) const {
    const sim::SoilMaterial& mat = *s.mat;
    const double m = mat.mass;
    const double* si = s.stress;
    SoilSums<D> sum = out;  // a local: the arrays read cannot alias it
    sph::for_each_within<D>(partners, x, s.x, support2, [&](std::size_t j, const sph::Vec<D>& xij, double r2) {
      const double r = std::sqrt(r2);
      const double f = kernel.grad_factor(r);
      const sph::Vec<D> grad_w = f * xij;
      const sim::SoilWallContact& contact = (*walls)[body[j]];
      const sph::Vec<D> fw = m * s.inv_rho2 * (physics::stress_dot<D>(si, grad_w) + physics::stress_dot<D>(&stress[j * K], grad_w));
      const sph::Vec<D>& nj = normal[j];
      sum.normal += nj;
      sum.rate += physics::continuity_rate<D>(m, s.v, grad_w);
      sum.acc += repulsion.factor(r) * xij;
      if (s.pore) sum.acc += s.pore->pore_factor(s.pterm, s.pore->pore_term(x[j][sph::kVertical]), f, m) * xij;
      if (seepage) {
        sum.acc += (seepage->water_mass / m * seepage->pressure_factor(p[j], rho[j], porosity[s.i], m / s.rho, f)) * xij;
      }
      const sph::Vec<D> vij = s.v - wall_velocity[j];
      if (contact.contact == scene::WallContact::NoSlip) {
        sum.acc += fw - (m * av.pi(vij.dot(xij), r2, mat.c_p, s.rho)) * grad_w;
        sum.grad_v -= (m / s.rho) * vij * grad_w.transpose();
        return;
      }
      // Sliding over the wall's particles is neither lifted nor dragged by the viscosity.
      const sph::Vec<D> v_normal = vij.dot(nj) * nj;
      sum.acc -= (m * av.pi(v_normal.dot(xij), r2, mat.c_p, s.rho)) * grad_w;
      const sph::Vec<D> push = fw.dot(nj) * nj;
      sum.grad_v -= (m / s.rho) * v_normal * grad_w.transpose();
      if (contact.contact == scene::WallContact::Coulomb) {
        sum.f_coulomb += push;
        sum.mu = std::max(sum.mu, contact.mu);
      } else {
        sum.acc += push;
      }
    });
    out = sum;
  }
};

}  // namespace landslide::interactions

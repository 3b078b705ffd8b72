#pragma once
// Water–wall: what a water particle i gathers from the wall particles j within its support
// (Adami et al. 2012, J. Comput. Phys. 231:7057: walls carry the pressure and, for no-slip,
// the velocity extrapolated from the water, adami_wall.hpp).
//   dvᵢ/dt ⊃ Σⱼ [−mⱼ (pᵢ/ρᵢ² + pⱼ/ρⱼ²) − mⱼ Πᵢⱼ] ∇ᵢWᵢⱼ + Rᵢⱼ     Πᵢⱼ against the wall's
//            no-slip velocity, and only for no-slip walls (laminar: laminar_viscosity.hpp);
//            Rᵢⱼ the short-range repulsion (wall_repulsion.hpp)
//   dρᵢ/dt ⊃ Σⱼ mⱼ vᵢ·∇ᵢWᵢⱼ                                      continuity against the wall at rest
// Walls take no part in the XSPH drift: their dummy velocities are not a flow to move with.
// Reads: position, predicted velocity and density, the pressure term p/ρ², the wall flags.
// Writes: only its sums. Few water particles touch a wall, so this loop stays scalar.
#include <cstdint>

#include "interactions/water_water.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/continuity.hpp"
#include "physics/laminar_viscosity.hpp"
#include "physics/pressure_gradient.hpp"
#include "physics/wall_repulsion.hpp"
#include "sph/neighbour_lists.hpp"
#include "sph/particle_fields.hpp"
#include "sph/vec.hpp"

namespace landslide::interactions {

template <int D, typename Kernel>
struct WaterWall {
  Kernel kernel;
  double support2;
  double m, c0;
  bool laminar;
  physics::ArtificialViscosity av;
  physics::LaminarViscosity viscosity;
  physics::WallRepulsion repulsion;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const float* pterm;
  const std::uint8_t* flags;

  void gather(std::size_t i, const std::int32_t* first, const std::int32_t* last, WaterSums<D>& out) const {
    const sph::Vec<D> xi = x[i], vi = v[i];
    const double rho_i = rho[i], pt_i = pterm[i];
    sph::for_each_within<D>({first, last}, x, xi, support2, [&](std::size_t j, const sph::Vec<D>& xij, double r2) {
      const double r = std::sqrt(r2);
      const double f = kernel.grad_factor(r);
      const bool no_slip = flags[j] & sph::kNoSlip;
      double scalar = physics::pressure_gradient_factor(m, pt_i, pterm[j]);
      if (no_slip && !laminar) scalar -= m * av.pi((vi - v[j]).dot(xij), r2, c0, 0.5 * (rho_i + rho[j]));
      out.rate += physics::continuity_rate<D>(m, vi, xij) * f;
      out.acc += (scalar * f) * xij;
      if (no_slip && laminar) out.acc += viscosity.factor(m, f, r2, rho_i, rho[j]) * sph::Vec<D>(vi - v[j]);
      out.acc += repulsion.factor(r) * xij;
    });
  }
};

}  // namespace landslide::interactions

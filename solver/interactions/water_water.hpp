#pragma once
// Water–water: what a water particle i gathers from the water particles j within its support.
//   dvᵢ/dt ⊃ Σⱼ [−mⱼ (pᵢ/ρᵢ² + pⱼ/ρⱼ²) − mⱼ Πᵢⱼ] ∇ᵢWᵢⱼ    pressure_gradient.hpp, artificial_viscosity.hpp
//            (laminar: Πᵢⱼ is replaced by the viscous term of laminar_viscosity.hpp)
//   dρᵢ/dt ⊃ Σⱼ mⱼ vᵢⱼ·∇ᵢWᵢⱼ + Dᵢⱼ                          continuity.hpp, density_diffusion.hpp
//   δvᵢ    = Σⱼ −ε Vⱼ Wᵢⱼ vᵢⱼ                                 xsph.hpp
// with ∇ᵢWᵢⱼ = F(r) xᵢⱼ. Reads: position, predicted velocity and density, the pressure term
// p/ρ², the volume m/ρ, and under the seepage coupling the porosity (no density diffusion in a
// slide's pores, where ρ̄ = n ρ must differ from the open water's). Writes: only its sums.
// The loop over the partners is one SIMD loop: every term is a select, not a branch, and a
// partner beyond the support (the lists' skin) adds an exact zero.
#include <cstdint>

#include "physics/artificial_viscosity.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/laminar_viscosity.hpp"
#include "physics/pressure_gradient.hpp"
#include "sph/vec.hpp"

namespace landslide::interactions {

// The sums a water particle gathers (its acceleration, density rate and XSPH drift).
template <int D>
struct WaterSums {
  sph::Vec<D> acc = sph::Vec<D>::Zero();
  double rate = 0.0;
  sph::Vec<D> drift = sph::Vec<D>::Zero();
};

// The options of a run's water that change the pair loop (template switches: each variant
// keeps only its own arithmetic).
struct WaterOptions {
  bool laminar, diffuse, xsph, pores;
};

template <int D, typename Kernel>
struct WaterWater {
  Kernel kernel;
  double support2;  // (2h)²
  double m, c0, xsph_epsilon;
  physics::ArtificialViscosity av;
  physics::LaminarViscosity laminar;
  physics::DensityDiffusion diffusion;
  const sph::Vec<D>* x;
  const sph::Vec<D>* v;
  const double* rho;
  const float* pterm;
  const float* vol;
  const double* porosity;  // seepage coupling only

  template <bool kLaminar, bool kDiffuse, bool kXsph, bool kPores>
  void gather(std::size_t i, const std::int32_t* first, const std::int32_t* last, WaterSums<D>& out) const;

  void gather(const WaterOptions& o, std::size_t i, const std::int32_t* first, const std::int32_t* last,
              WaterSums<D>& out) const {
    // Sixteen variants; the run takes one, the same for every particle.
    const int key = o.laminar * 8 + o.diffuse * 4 + o.xsph * 2 + o.pores;
    switch (key) {
#define LANDSLIDE_WATER_CASE(k) \
  case k: gather<(k & 8) != 0, (k & 4) != 0, (k & 2) != 0, (k & 1) != 0>(i, first, last, out); break;
      LANDSLIDE_WATER_CASE(0) LANDSLIDE_WATER_CASE(1) LANDSLIDE_WATER_CASE(2) LANDSLIDE_WATER_CASE(3)
      LANDSLIDE_WATER_CASE(4) LANDSLIDE_WATER_CASE(5) LANDSLIDE_WATER_CASE(6) LANDSLIDE_WATER_CASE(7)
      LANDSLIDE_WATER_CASE(8) LANDSLIDE_WATER_CASE(9) LANDSLIDE_WATER_CASE(10) LANDSLIDE_WATER_CASE(11)
      LANDSLIDE_WATER_CASE(12) LANDSLIDE_WATER_CASE(13) LANDSLIDE_WATER_CASE(14) LANDSLIDE_WATER_CASE(15)
#undef LANDSLIDE_WATER_CASE
    }
  }
};

template <int D, typename Kernel>
template <bool kLaminar, bool kDiffuse, bool kXsph, bool kPores>
void WaterWater<D, Kernel>::gather(std::size_t i, const std::int32_t* first, const std::int32_t* last,
                                   WaterSums<D>& out) const {
  const double* xs = x->data();
  const double* vs = v->data();
  double xi[3] = {}, vi[3] = {};
  for (int d = 0; d < D; ++d) xi[d] = xs[D * i + d], vi[d] = vs[D * i + d];
  const double rho_i = rho[i], pt_i = pterm[i];
  const bool open_i = !kPores || porosity[i] >= 1.0;
  const double av_eps2 = av.eps2(), r_floor = 1e-9 * kernel.h;
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, rate = 0.0, d0 = 0.0, d1 = 0.0, d2 = 0.0;
  const int count = static_cast<int>(last - first);
  // With AVX2 or AVX-512 (the release-native preset) one SIMD loop over the partners; SSE2's
  // two lanes without a gather lose to the scalar loop, which keeps its selects.
#if defined(__AVX2__)
#pragma omp simd reduction(+ : a0, a1, a2, rate, d0, d1, d2)
#endif
  for (int k = 0; k < count; ++k) {
    const auto j = static_cast<std::size_t>(first[k]);
    double xij[3] = {}, vij[3] = {};
    double r2 = 0.0, vdx = 0.0;
    for (int d = 0; d < D; ++d) {
      xij[d] = xi[d] - xs[D * j + d];
      vij[d] = vi[d] - vs[D * j + d];
      r2 += xij[d] * xij[d];
      vdx += vij[d] * xij[d];
    }
    const double r = std::sqrt(r2);
    const double rho_j = rho[j];
    double scalar = physics::pressure_gradient_factor(m, pt_i, pterm[j]);
    double f = 0.0;
    if constexpr (kLaminar) {
      f = r2 < support2 ? kernel.grad_factor(r) : 0.0;
    } else {
      // One division for the kernel's 1/r and the viscosity's 1/((r² + ε) ρ̄); r is kept off
      // zero (coincident particles), where the kernel's inner piece, which needs no 1/r, applies.
      const double rho_mean = 0.5 * (rho_i + rho_j);
      const double denom = r2 + av_eps2;
      const double r_safe = r > r_floor ? r : r_floor;
      const double t = 1.0 / (r_safe * denom * rho_mean);
      f = r2 < support2 ? kernel.grad_factor(r, t * denom * rho_mean) : 0.0;
      scalar -= m * av.pi_q(vdx, denom, t * r_safe, c0, rho_mean);
    }
    double drate = m * vdx * f;  // continuity.hpp, unrolled for the SIMD loop
    if constexpr (kDiffuse) {
      const bool open = !kPores || (open_i && porosity[j] >= 1.0);
      const double dd = diffusion.rate(rho_i, rho_j, xij[sph::kVertical], f, static_cast<double>(vol[j]));
      drate += open ? dd : 0.0;
    }
    rate += drate;
    const double sf = scalar * f;
    double visc = 0.0;
    if constexpr (kLaminar) visc = laminar.factor(m, f, r2, rho_i, rho_j);
    double wx = 0.0;
    if constexpr (kXsph) wx = -xsph_epsilon * static_cast<double>(vol[j]) * (r2 < support2 ? kernel.w(r) : 0.0);
    a0 += sf * xij[0] + visc * vij[0];
    a1 += sf * xij[1] + visc * vij[1];
    if constexpr (D == 3) a2 += sf * xij[2] + visc * vij[2];
    d0 += wx * vij[0];
    d1 += wx * vij[1];
    if constexpr (D == 3) d2 += wx * vij[2];
  }
  out.acc[0] += a0;
  out.acc[1] += a1;
  out.rate += rate;
  out.drift[0] += d0;
  out.drift[1] += d1;
  if constexpr (D == 3) {
    out.acc[2] += a2;
    out.drift[2] += d2;
  }
}

}  // namespace landslide::interactions

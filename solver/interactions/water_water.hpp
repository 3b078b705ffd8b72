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
  // Components as scalars and the parameters as local copies: arrays and members read through
  // `this` keep GCC from vectorising the loop (they stay in memory).
  const double xi0 = xs[D * i], xi1 = xs[D * i + 1], xi2 = D == 3 ? xs[D * i + 2] : 0.0;
  const double vi0 = vs[D * i], vi1 = vs[D * i + 1], vi2 = D == 3 ? vs[D * i + 2] : 0.0;
  const Kernel kern = kernel;
  const physics::ArtificialViscosity visc_av = av;
  const physics::LaminarViscosity visc_lam = laminar;
  const physics::DensityDiffusion diff = diffusion;
  const double m_j = m, c = c0, eps = xsph_epsilon, s2 = support2;
  const double* rho_s = rho;
  const float* pt = pterm;
  const float* vol_s = vol;
  const double* por = porosity;
  const double rho_i = rho_s[i], pt_i = pt[i];
  const bool open_i = !kPores || por[i] >= 1.0;
  const double av_eps2 = visc_av.eps2(), r_floor = 1e-9 * kern.h;
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, rate = 0.0, d0 = 0.0, d1 = 0.0, d2 = 0.0;
  const int count = static_cast<int>(last - first);
  // With AVX2 or AVX-512 (the release-native preset) one SIMD loop over the partners; SSE2's
  // two lanes without a gather lose to the scalar loop, which keeps its selects.
#if defined(__AVX2__)
#pragma omp simd reduction(+ : a0, a1, a2, rate, d0, d1, d2)
#endif
  for (int k = 0; k < count; ++k) {
    const std::int32_t j = first[k];
    const double x0 = xi0 - xs[D * j], x1 = xi1 - xs[D * j + 1], x2 = D == 3 ? xi2 - xs[D * j + 2] : 0.0;
    const double v0 = vi0 - vs[D * j], v1 = vi1 - vs[D * j + 1], v2 = D == 3 ? vi2 - vs[D * j + 2] : 0.0;
    const double r2 = x0 * x0 + x1 * x1 + x2 * x2;
    const double vdx = v0 * x0 + v1 * x1 + v2 * x2;
    const double r = std::sqrt(r2);
    const double rho_j = rho_s[j];
    double scalar = physics::pressure_gradient_factor(m_j, pt_i, pt[j]);
    double f = 0.0;
    if constexpr (kLaminar) {
      f = r2 < s2 ? kern.grad_factor(r) : 0.0;
    } else {
      // One division for the kernel's 1/r and the viscosity's 1/((r² + ε) ρ̄); r is kept off
      // zero (coincident particles), where the kernel's inner piece, which needs no 1/r, applies.
      const double rho_mean = 0.5 * (rho_i + rho_j);
      const double denom = r2 + av_eps2;
      const double r_safe = r > r_floor ? r : r_floor;
      const double t = 1.0 / (r_safe * denom * rho_mean);
      f = r2 < s2 ? kern.grad_factor(r, t * denom * rho_mean) : 0.0;
      scalar -= m_j * visc_av.pi_q(vdx, denom, t * r_safe, c, rho_mean);
    }
    double drate = m_j * vdx * f;  // continuity.hpp, unrolled for the SIMD loop
    if constexpr (kDiffuse) {
      const bool open = !kPores || (open_i & (por[j] >= 1.0));  // &: no branch
      static_assert(sph::kVertical == 1, "x1 is the vertical");
      const double dd = diff.rate(rho_i, rho_j, x1, f, static_cast<double>(vol_s[j]));
      drate += open ? dd : 0.0;
    }
    rate += drate;
    const double sf = scalar * f;
    double visc = 0.0;
    if constexpr (kLaminar) visc = visc_lam.factor(m_j, f, r2, rho_i, rho_j);
    double wx = 0.0;
    if constexpr (kXsph) wx = -eps * static_cast<double>(vol_s[j]) * (r2 < s2 ? kern.w(r) : 0.0);
    a0 += sf * x0 + visc * v0;
    a1 += sf * x1 + visc * v1;
    if constexpr (D == 3) a2 += sf * x2 + visc * v2;
    d0 += wx * v0;
    d1 += wx * v1;
    if constexpr (D == 3) d2 += wx * v2;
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

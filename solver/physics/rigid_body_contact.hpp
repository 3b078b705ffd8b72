#pragma once
// A rigid slide sliding freely (the rigid block/wedge comparison model, issue 7): the body
// translates as one, without rotation (a block on a plane ramp, as in Heller's block slides),
//   M dV/dt = M g + F_water + Σ_k N_k n_k + F_f,
// where F_water is the sum of the interface coupling's reactions on the body's particles
// (soil_water_coupling.hpp: the body is a moving wall for the water, and the water's pressure
// and viscosity push back on it), n_k the unit normals of the walls it touches, N_k ≥ 0 their
// normal reactions and F_f the Coulomb friction, |F_f| ≤ μ Σ N_k (μ = tan δ, the slide's
// basal friction or the walls'). The walls are unilateral and the contact is inelastic:
//   - acceleration: the walls push, N_k ≥ 0, just enough that A·n_k ≥ 0, and only those the
//     body presses on (N_k = 0 where A·n_k > 0): Signorini's conditions, solved by projected
//     Gauss–Seidel on the N_k, so that a corner of two walls stops a body pressed into it;
//   - friction: opposes the slip the body would have by the end of the step, u = V_t + Δt A_t,
//     with magnitude min(μ Σ N_k/M, |u|/Δt): a body whose driving force friction can hold stays
//     at rest (static friction), and sliding friction never reverses the slip within a step
//     (before the first step, Δt unknown, a body at rest is held by up to μ Σ N_k/M);
//   - velocity: after each step a velocity that approaches a touching wall loses its normal
//     part, by the same conditions on impulses (a plastic impact, as at the ramp's toe).
// A body particle touches a wall particle of the first layer (Δx/2 behind the wall's surface)
// when it sits within Δx of the surface, in front of that particle:
//   Δx/2 < (x_b − x_w)·n_w < 3Δx/2,  |(x_b − x_w) − ((x_b − x_w)·n_w) n_w| < 3Δx/4.
// Within Δx, not Δx/2: a body's lattice meets an oblique wall in steps, and the particles of its
// lowest row stand between 0 and Δx from the surface; with Δx/2 the body would fall free
// between contacts. The lateral 3Δx/4 always finds a wall particle under a touching one (they
// are Δx apart along the wall). Rotation, and the body's contact with soil or other bodies, are
// not modelled: a freely sliding rigid slide is the scene's only slide.
#include <algorithm>
#include <array>
#include <cmath>

#include "sph/vec.hpp"

namespace landslide::physics {

template <int D>
struct RigidContact {
  static constexpr int kMaxNormals = 6;
  std::array<sph::Vec<D>, kMaxNormals> normals = [] {
    std::array<sph::Vec<D>, kMaxNormals> zero;
    zero.fill(sph::Vec<D>::Zero());
    return zero;
  }();
  int count = 0;
  double mu = 0.0;  // the largest friction coefficient among the touching walls

  // Forgets the walls of the last evaluation (no copy of the unused normals' storage).
  void clear() {
    count = 0;
    mu = 0.0;
  }

  // One touching wall particle's normal; normals within ~8° of one already held are the same
  // wall face (a straight wall's particles share their normal).
  void add(const sph::Vec<D>& n, double wall_mu) {
    mu = std::max(mu, wall_mu);
    for (int k = 0; k < count; ++k) {
      if (normals[k].dot(n) > 0.99) return;
    }
    if (count < kMaxNormals) normals[count++] = n;
  }

  static bool touches(const sph::Vec<D>& x_bw, const sph::Vec<D>& n_w, double dx) {
    const double d = x_bw.dot(n_w);
    return d > 0.5 * dx && d < 1.5 * dx && (x_bw - d * n_w).squaredNorm() < 0.5625 * dx * dx;
  }

  // The body's acceleration once the walls push back and friction acts, from the free one
  // (gravity and water) and the velocity v at the evaluation.
  sph::Vec<D> constrain(sph::Vec<D> a, const sph::Vec<D>& v, double dt) const {
    if (count == 0) return a;
    double push = 0.0;  // Σ N_k / M
    a = unilateral(a, &push);
    if (push <= 0.0 || mu <= 0.0) return a;
    // The slip is what the walls leave of v + Δt a. Before the first step (Δt = 0) a body at
    // rest tests a itself: friction holds what it can.
    const bool at_rest_unstepped = dt <= 0.0 && project(v).squaredNorm() == 0.0;
    const sph::Vec<D> slip = at_rest_unstepped ? a : project(v + dt * a);
    const double u = slip.norm();
    if (u <= 0.0) return a;
    const double cap = at_rest_unstepped ? u : (dt > 0.0 ? u / dt : mu * push);
    return a - (std::min(mu * push, cap) / u) * slip;
  }

  // v without the parts that approach a touching wall (the plastic impact).
  sph::Vec<D> project(const sph::Vec<D>& v) const { return unilateral(v, nullptr); }

 private:
  // q + Σ λ_k n_k with λ_k ≥ 0, q·n_k ≥ 0 after, and λ_k = 0 where q·n_k > 0 (Signorini's
  // conditions), by projected Gauss–Seidel on the λ_k: a wall may give back the push another
  // one takes over, so a corner stops a body that gravity presses into it instead of squeezing
  // it out sideways. Σ λ_k goes to *total.
  sph::Vec<D> unilateral(sph::Vec<D> q, double* total) const {
    std::array<double, kMaxNormals> lambda{};
    for (int sweep = 0; sweep < 200; ++sweep) {
      double change = 0.0;
      for (int k = 0; k < count; ++k) {
        const double next = std::max(0.0, lambda[k] - q.dot(normals[k]));
        q += (next - lambda[k]) * normals[k];
        change = std::max(change, std::abs(next - lambda[k]));
        lambda[k] = next;
      }
      if (change <= 1e-14 * (1.0 + q.norm())) break;
    }
    if (total) {
      *total = 0.0;
      for (int k = 0; k < count; ++k) *total += lambda[k];
    }
    return q;
  }
};

}  // namespace landslide::physics

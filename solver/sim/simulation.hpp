#pragma once
// One SPH run: particles, neighbour grid, the active physics, and the time integrator.
// Kick-drift-kick (velocity Verlet) with one evaluation of the rates per step:
//   v^{n+½} = vⁿ + ½Δt aⁿ,  ρ^{n+½} = ρⁿ + ½Δt ρ̇ⁿ,  x^{n+1} = xⁿ + Δt v^{n+½},
//   rates a^{n+1}, ρ̇^{n+1} at x^{n+1} with the predicted v^{n+½} + ½Δt aⁿ and ρ^{n+½} + ½Δt ρ̇ⁿ,
//   v^{n+1} = v^{n+½} + ½Δt a^{n+1},  ρ^{n+1} = ρ^{n+½} + ½Δt ρ̇^{n+1}.
// The state at a step boundary (x, v, ρ, a, ρ̇, t, Δt, step) is all a checkpoint needs, so a
// resumed run repeats the continuous one bit for bit. Each particle gathers its own
// neighbours in a fixed order, so results do not depend on the thread count either, nor on
// the schedule: neighbour loops hand out particles in dynamic chunks, because in cell order a
// static split gives one thread the floor's walls (cheap) and the other the water above.
#include <cstdint>
#include <optional>
#include <vector>

#include "physics/cubic_spline.hpp"
#include "physics/rigid_body_contact.hpp"
#include "physics/tait_eos.hpp"
#include "physics/trapped_water_drainage.hpp"
#include "physics/wendland_c2.hpp"
#include "sim/config.hpp"
#include "sim/diagnostic.hpp"
#include "sim/list_groups.hpp"
#include "sph/cell_grid.hpp"
#include "sph/neighbour_lists.hpp"
#include "sph/particle_store.hpp"

namespace landslide::sim {

// Which soil–water coupling an evaluation runs (a template switch: each keeps its plain loops).
enum class CouplingMode { None, Interface, Seepage };

template <int D>
class Simulation {
 public:
  // Takes the initial particles over (and frees them as the store fills).
  Simulation(Config<D> config, InitialParticles<D>&& initial);

  const Config<D>& config() const { return config_; }
  // Mutable access may move particles (a checkpoint's restore, a test's set-up), so the
  // neighbour lists are rebuilt at the next evaluation.
  sph::ParticleStore<D>& particles() {
    lists_stale_ = true;
    return store_;
  }
  const sph::ParticleStore<D>& particles() const { return store_; }
  std::size_t size() const { return store_.size(); }
  std::size_t fluid_count() const { return fluid_count_; }
  std::size_t soil_count() const { return soil_count_; }

  double time() const { return time_; }
  double dt() const { return dt_; }
  std::int64_t step_count() const { return step_; }
  std::int64_t lost_count() const { return lost_; }
  // Whether particle i was binned at the last evaluation (lost and escaped particles are not).
  bool in_grid(std::size_t i) const { return !grid_.parked(i); }
  // Trades of trapped water out of the slide so far (trapped_water_drainage.hpp).
  std::int64_t drained_count() const { return drained_; }

  // Advances one step; a diagnostic means the guard stopped the run (state is not advanced
  // further and must not be written as a result).
  std::optional<Diagnostic> step();

  // For checkpoints: the scalars of the integrator state (fields live in particles()).
  void restore(double time, double dt, std::int64_t step, std::int64_t drained);

 private:
  template <CouplingMode C, typename Kernel>
  void evaluate(const Kernel& kernel);
  void evaluate_rates();
  void bin_particles();
  void update_neighbours(double support2);
  std::optional<Diagnostic> check_and_choose_dt();
  Diagnostic diagnose(std::size_t i, std::string quantity, double value, std::string advice) const;
  std::optional<Diagnostic> handle_outside();
  bool over_a_side(const sph::Vec<D>& x) const;
  void kick_soil_stress(double half, bool opening);
  void shepard_stress();
  void start_partial_density();
  void rigid_body_rates();
  void rigid_body_velocity();
  void drain_trapped_water();

  Config<D> config_;
  physics::TaitEos eos_;
  sph::ParticleStore<D> store_;
  sph::CellGrid<D> grid_;
  // The partners of each particle by phase (kListWater, kListSoil, kListWall), listed out to
  // the support plus skin_ and rebuilt once a pair may have closed by skin_ (drift_ bounds
  // every particle's travel since the build), or when positions jumped or a particle left the
  // grid (lists_stale_).
  Lists<D> lists_;
  double skin_ = 0.0, drift_ = 0.0;
  bool lists_stale_ = true;
  // The run's kernels, their gradients normalised on the lattice once (the scene picks one).
  physics::CubicSpline<D> cubic_;
  physics::WendlandC2<D> wendland_;
  std::size_t fluid_count_ = 0, soil_count_ = 0;
  double time_ = 0.0, dt_ = 0.0;
  double eval_time_ = 0.0;  // the time of the state evaluate_rates() sees (a prescribed body's a(t))
  physics::RigidContact<D> rigid_contact_;  // the walls a freely sliding body touched at the last evaluation
  std::int64_t step_ = 0;
  std::int64_t outside_ = 0;  // particles outside the grid at the last build
  std::int64_t lost_ = 0;     // water or soil taken out of the run after leaving through the open air
  std::int64_t drained_ = 0;  // trades of trapped water out of the slide
  double lattice_sum_ = 0.0;  // Σ W around a particle of a full lattice of spacing Δx (the run's kernel; drainage only)
  std::optional<Diagnostic> initial_problem_;  // a bad initial state, reported by the first step()
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace landslide::sim

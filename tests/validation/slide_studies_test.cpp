// The paper's two studies at coarse resolution (the full ones are in the validation report,
// bash bench/run.sh report): V7, the Heller & Hager sweep, reduced to its trend (a faster slide
// makes the larger wave, by the formula's factor), and V10, the dilatancy study, reduced to its
// finding (the associated rule under Bui's potential over-dilates, far beyond ψ = 0 and beyond
// the plane-strain α_ψ form at the same ψ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fast_slide_formula.hpp"
#include "scene/particle_layout.hpp"
#include "scene_run.hpp"

namespace landslide::testing {
namespace {

double formula_amplitude(double launch) { return fast_slide_formula(impact_speed(launch)).max_amplitude; }

double simulated_amplitude(double launch) {
  const double c = launch / std::numbers::sqrt2;
  const auto r = run_scene("scenes/fast_slide_subaerial.yaml",
                           {"resolution.dx=0.03", "run.end_time=1.6", "run.output_interval=0",
                            "slides[0].initial_velocity.x=" + std::to_string(c),
                            "slides[0].initial_velocity.y=" + std::to_string(-c)},
                           2);
  EXPECT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  return filtered_max_crest(r, {"g2", "g3", "g4"});
}

TEST(V7HellerHagerTrend, FasterSlideMakesTheLargerWaveByTheFormulasFactor) {
  const double slow = simulated_amplitude(2.0), fast = simulated_amplitude(6.0);
  const double slow_formula = formula_amplitude(2.0), fast_formula = formula_amplitude(6.0);
  std::printf("a_M: launch 2 m/s %.3f m (formula %.3f m), launch 6 m/s %.3f m (formula %.3f m)\n", slow, slow_formula,
              fast, fast_formula);
  // The interface coupling's impermeable slide makes waves about 40 % above the formula
  // (docs/validation/README.md); the coarse test holds each within +-60 % and the ratio, the
  // sweep's trend, within +-25 % of the formula's (1.71).
  EXPECT_NEAR(slow, slow_formula, 0.6 * slow_formula);
  EXPECT_NEAR(fast, fast_formula, 0.6 * fast_formula);
  const double ratio = fast / slow, formula_ratio = fast_formula / slow_formula;
  EXPECT_NEAR(ratio, formula_ratio, 0.25 * formula_ratio);
}

// The soil's mean volumetric strain ln(ρ0/ρ) at the end, positive for dilation, and the top of
// the slide (the deposit's highest point).
struct SlideState {
  double volumetric_strain, top;
};

SlideState slow_slide(double dilatancy_deg, const std::string& potential) {
  const auto r = run_scene("scenes/slow_slide_submerged.yaml",
                           {"resolution.dx=0.04", "run.end_time=1.2", "run.output_interval=0",
                            "slides[0].drucker_prager.dilatancy_deg=" + std::to_string(dilatancy_deg),
                            "slides[0].drucker_prager.plastic_potential=" + potential},
                           2);
  EXPECT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const auto& store = r.sim->particles();
  const auto* rho = store.f64(sph::Field::Density);
  const auto* x = store.vec(sph::Field::Position);
  const auto* phase = store.u8(sph::Field::Phase);
  double sum = 0.0, top = -1e9;
  int count = 0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (phase[i] != static_cast<std::uint8_t>(scene::Phase::Soil)) continue;
    sum += std::log(1950.0 / rho[i]);
    top = std::max(top, x[i][1]);
    ++count;
  }
  return {sum / count, top};
}

// V10's finding on the slow slide (φ = 10°): Bui's g = √J2 + 3 I1 sinψ at ψ = φ swells the
// slide far beyond the ψ = 0 run, and well beyond the α_ψ form at the same ψ.
TEST(V10Dilatancy, AssociatedBuiPotentialOverDilatesTheSlowSlide) {
  const SlideState none = slow_slide(0.0, "PLASTIC_POTENTIAL_ALPHA_PSI");
  const SlideState bui = slow_slide(10.0, "PLASTIC_POTENTIAL_BUI2008");
  const SlideState alpha = slow_slide(10.0, "PLASTIC_POTENTIAL_ALPHA_PSI");
  std::printf("eps_v (top): psi 0 %+.3f (%.2f m), psi = phi Bui %+.3f (%.2f m), psi = phi alpha_psi %+.3f (%.2f m)\n",
              none.volumetric_strain, none.top, bui.volumetric_strain, bui.top, alpha.volumetric_strain, alpha.top);
  EXPECT_GT(bui.volumetric_strain, none.volumetric_strain + 0.3);
  EXPECT_GT(bui.volumetric_strain, alpha.volumetric_strain + 0.3);
  EXPECT_GT(bui.top, none.top + 0.1);  // it swells up out of its place on the slope
}

}  // namespace
}  // namespace landslide::testing

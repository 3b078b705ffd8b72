// Soil (Drucker–Prager) behaviour at coarse resolution: a confined column keeps its geostatic
// K0 stress; an elastic column loaded from zero stress settles to the elastic K0 = ν/(1 − ν);
// slopes flatter than φ stand and steeper ones fail; the Bui (2008) column collapses to rest
// keeping its plateau (V4). The fine V4 and V5 runs are in bench/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "soil_checks.hpp"

namespace landslide::testing {
namespace {

// The column of the V4 scene with a second wall at x = 0.2: nothing can fail.
const std::vector<std::string> kConfined = {"resolution.dx=0.005", "run.output_interval=0",
                                            "terrain.walls[0].polyline.points[2].x=0.2",
                                            "terrain.walls[0].polyline.points[3].x=0.2"};

TEST(SoilAtRest, ConfinedColumnKeepsItsGeostaticK0Stress) {
  auto overrides = kConfined;
  overrides.push_back("run.end_time=0.1");
  const auto r = run_scene("scenes/column_collapse_bui2008.yaml", overrides, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const auto c = column_stress(r);
  EXPECT_NEAR(c.syy_ratio, 1.0, 0.03);
  EXPECT_NEAR(c.k_ratio, 1.0 - std::sin(21.9 * M_PI / 180.0), 0.02);  // Jáky K0
  EXPECT_LT(c.max_speed, 1e-3);
  EXPECT_LT(c.max_plastic, 1e-4);
}

TEST(SoilAtRest, ElasticColumnLoadedFromZeroStressSettlesToTheElasticK0) {
  // Cohesion keeps it elastic; no stress diffusion (it would pull σ_xx towards the Jáky K0).
  // Gravity applied at once makes the column ring about its equilibrium (up to twice the
  // weight), so the ratios are averaged over t in [0.05, 0.15] s.
  auto overrides = kConfined;
  for (const char* o : {"run.end_time=0.15", "slides[0].drucker_prager.initial_stress=INITIAL_STRESS_NONE",
                        "slides[0].drucker_prager.cohesion=1e6", "numerics.artificial_stress=false",
                        "numerics.stress_regularisation=STRESS_REGULARISATION_NONE",
                        "terrain.walls[0].contact=WALL_CONTACT_FREE_SLIP"}) {
    overrides.push_back(o);
  }
  auto r = prepare_scene("scenes/column_collapse_bui2008.yaml", overrides, 2);
  double sxx = 0.0, syy = 0.0, geo = 0.0, plastic = 0.0;
  int samples = 0;
  while (r.sim->time() < 0.15) {
    const auto problem = r.sim->step();
    ASSERT_FALSE(problem) << problem->message();
    if (r.sim->time() < 0.05 || r.sim->step_count() % 20 != 0) continue;
    const auto c = column_stress(r);
    sxx += c.sxx;
    syy += c.syy;
    geo += c.geo;
    plastic = std::max(plastic, c.max_plastic);
    ++samples;
  }
  ASSERT_GT(samples, 100);
  const double nu = 0.3;
  EXPECT_NEAR(sxx / syy, nu / (1.0 - nu), 0.05 * nu / (1.0 - nu));  // uniaxial strain
  EXPECT_NEAR(syy / geo, 1.0, 0.1);
  EXPECT_LT(plastic, 1e-9);
}

// INITIAL_STRESS_SETTLE finds the elastic balance before the run starts: between free-slip
// walls the column is in uniaxial strain, σ_xx/σ_yy = ν/(1 − ν) (not K0's 1 − sinφ), with
// σ_yy its weight. High friction (φ = 40°) keeps that state inside the yield surface; the
// run after it then stays at rest.
TEST(SoilAtRest, SettledColumnStartsInItsElasticBalance) {
  auto overrides = kConfined;
  for (const char* o : {"run.end_time=0.05", "slides[0].drucker_prager.initial_stress=INITIAL_STRESS_SETTLE",
                        "slides[0].drucker_prager.friction_deg=40",
                        "numerics.stress_regularisation=STRESS_REGULARISATION_NONE",
                        "terrain.walls[0].contact=WALL_CONTACT_FREE_SLIP"}) {
    overrides.push_back(o);
  }
  auto r = prepare_scene("scenes/column_collapse_bui2008.yaml", overrides, 2);
  ASSERT_TRUE(r.config.settled);
  const auto start = column_stress(r);
  const double nu = 0.3;
  std::printf("settled over %.3f s (%lld steps), residual speed %.2e m/s: sxx/syy %.4f (elastic %.4f), syy/geo %.4f\n",
              r.config.settled->duration, static_cast<long long>(r.config.settled->steps),
              r.config.settled->residual_speed, start.k_ratio, nu / (1.0 - nu), start.syy_ratio);
  EXPECT_NEAR(start.k_ratio, nu / (1.0 - nu), 0.03 * nu / (1.0 - nu));
  EXPECT_NEAR(start.syy_ratio, 1.0, 0.03);
  EXPECT_LT(r.config.settled->residual_speed, 1e-3);
  double fastest = 0.0;
  while (r.sim->time() < 0.05) {
    const auto problem = r.sim->step();
    ASSERT_FALSE(problem) << problem->message();
    fastest = std::max(fastest, column_stress(r).max_speed);
  }
  EXPECT_LT(fastest, 1e-3);
  const auto end = column_stress(r);
  EXPECT_NEAR(end.k_ratio, start.k_ratio, 0.02);
  EXPECT_LT(end.max_plastic, 1e-4);  // as the K0 column: the free top, at the apex
}

struct SlopeOutcome {
  double front_moved = 0.0, height_lost = 0.0;
};

SlopeOutcome slope(double angle_deg) {
  const double length = 0.08 / std::tan(angle_deg * M_PI / 180.0);
  const auto r = run_scene("tests/scenes/soil_slope.yaml",
                           {"slides[0].region.polygon.vertices[1].x=" + std::to_string(length), "run.end_time=0.25"},
                           2);
  EXPECT_EQ(r.outcome.status, sim::RunStatus::Completed);
  const auto& front = r.series("front");
  const auto& height = r.series("height");
  return {front.values[front.values.size() - 2] - front.values[0], height.values.front() - height.values.back()};
}

TEST(SoilSlope, FlatterThanTheFrictionAngleStandsSteeperFails) {
  const auto stands = slope(15.0);
  EXPECT_LT(stands.front_moved, 0.003) << "a 15 degree slope of phi = 21.9 soil";
  EXPECT_LT(stands.height_lost, 0.002);
  const auto fails = slope(30.0);
  EXPECT_GT(fails.front_moved, 0.008) << "a 30 degree slope of phi = 21.9 soil";
  EXPECT_GT(fails.height_lost, 0.008);
  std::printf("slope 15 deg: front %+.4f m, height %+.4f m; 30 deg: front %+.4f m, height %+.4f m\n",
              stands.front_moved, -stands.height_lost, fails.front_moved, -fails.height_lost);
}

// K0 is out of balance in a wedge: a slope that stands jolts when released from it. Settled
// first (INITIAL_STRESS_SETTLE, gravity loading), the same slope starts balanced.
TEST(SoilSlope, SettledStressStartsAStandingSlopeWithoutAJolt) {
  auto jolt = [](const char* initial_stress) {
    const double length = 0.08 / std::tan(15.0 * M_PI / 180.0);
    auto r = prepare_scene("tests/scenes/soil_slope.yaml",
                           {"slides[0].region.polygon.vertices[1].x=" + std::to_string(length),
                            std::string("slides[0].drucker_prager.initial_stress=") + initial_stress},
                           2);
    const auto* phase = r.sim->particles().u8(sph::Field::Phase);
    double fastest = 0.0;
    while (r.sim->time() < 0.1) {
      const auto problem = r.sim->step();
      EXPECT_FALSE(problem);
      if (problem) break;
      const auto* v = r.sim->particles().vec(sph::Field::Velocity);
      for (std::size_t i = 0; i < r.sim->size(); ++i) {
        if (phase[i] == kSoil) fastest = std::max(fastest, v[i].norm());
      }
    }
    return fastest;
  };
  const double k0 = jolt("INITIAL_STRESS_GEOSTATIC_K0"), settled = jolt("INITIAL_STRESS_SETTLE");
  std::printf("15 degree slope, fastest soil over 0.1 s: %.4f m/s from K0, %.4f m/s settled\n", k0, settled);
  EXPECT_LT(settled, 0.5 * k0);
}

// Stress regularisation against the checkerboard: the Bui column at Δx = 5 mm collapsing to
// t = 0.4 s, still flowing. The pressure noise (RMS of each interior particle's pressure minus
// the mean of its soil neighbours within 1.5Δx, in ρ g H0) is 0.046 with no regularisation and
// 0.0065 with the Shepard filter every 20 steps (at rest, t = 0.8 s: 0.064, 0.0022, and 0.0012
// with the diffusion; docs/notes/soil_stress_regularisation.md).
double pressure_noise(const SceneRun& r) {
  const auto& st = r.sim->particles();
  const auto* x = st.vec(sph::Field::Position);
  const double* s = st.f64(sph::Field::Stress);
  const auto* phase = st.u8(sph::Field::Phase);
  const double dx = r.config.dx;
  double sum2 = 0.0;
  int interior = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (phase[i] != kSoil) continue;
    double mean = 0.0;
    int count = 0;
    for (std::size_t j = 0; j < st.size(); ++j) {
      if (j == i || phase[j] != kSoil || (x[i] - x[j]).norm() >= 1.5 * dx) continue;
      mean += -(s[4 * j] + s[4 * j + 1] + s[4 * j + 3]) / 3.0;
      ++count;
    }
    if (count < 8) continue;
    const double pi = -(s[4 * i] + s[4 * i + 1] + s[4 * i + 3]) / 3.0;
    sum2 += std::pow(pi - mean / count, 2);
    ++interior;
  }
  EXPECT_GT(interior, 100);
  return std::sqrt(sum2 / std::max(interior, 1)) / (kRho * kG * kH0);
}

TEST(SoilRegularisation, ShepardFilterRemovesTheCheckerboard) {
  auto noise = [](const char* regularisation) {
    const auto r = run_scene("scenes/column_collapse_bui2008.yaml",
                             {"resolution.dx=0.005", "run.end_time=0.4", "run.output_interval=0",
                              std::string("numerics.stress_regularisation=") + regularisation},
                             2);
    expect_completed_inside(r);
    return pressure_noise(r);
  };
  const double none = noise("STRESS_REGULARISATION_NONE"), shepard = noise("STRESS_REGULARISATION_SHEPARD");
  std::printf("pressure noise at t = 0.4 s: %.4f rho g H0 unregularised, %.4f with the Shepard filter\n", none, shepard);
  EXPECT_LT(shepard, 0.2 * none);
  EXPECT_LT(shepard, 0.01);
}

// A rigid (cohesive) block sliding over a Coulomb floor decelerates at g tanδ. Its speed comes
// from the soil's kinetic energy, v = √(2 KE / M), its travel from the front probe. A floor that
// can pull the soil (the wall holding tension) let the block's elastic waves swing the basal
// stress far past its mean, and friction on the pressing parts then left this block 12 % slow
// at t = 0.15 s (and stopped it in less than half the time at Δx = 2.5 mm).
TEST(SoilOnWalls, CohesiveBlockSlidesOverACoulombFloorAsARigidBlock) {
  const auto r = run_scene("tests/scenes/soil_block_coulomb.yaml", {}, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const double mass = kRho * 0.2 * 0.02, decel = kG * std::tan(15.0 * M_PI / 180.0), t = 0.15;
  const double speed = std::sqrt(2.0 * r.series("kinetic").values.back() / mass);
  const auto& front = r.series("front");
  const double travel = front.values[front.values.size() - 2] - front.values[0];
  const double v_exact = 1.0 - decel * t, x_exact = t - 0.5 * decel * t * t;
  EXPECT_NEAR(speed, v_exact, 0.03 * v_exact) << "speed after " << t << " s";
  EXPECT_NEAR(travel, x_exact, 0.03 * x_exact) << "travel after " << t << " s";
  std::printf("Coulomb block: v %.4f m/s (rigid block %.4f), travel %.4f m (%.4f)\n", speed, v_exact, travel, x_exact);
}

// V4 coarse: the Bui (2008) column (a = 0.5) collapses and comes to rest with its plateau
// intact, having released as much energy as the same column does in SPHinXsys (its regression
// data, tests/2d_examples/test_2d_column_collapse: 19.992 -> 13.803 J/m at dp = 2 mm, E∞/E0 =
// 0.6904; this run at H0/Δx = 20 leaves 0.726, at 40 the bench gets 0.707). The run-out is
// checked against a regression band here; its error against Lube et al.'s 1.2a law
// (L∞ = 0.32 m) and the aluminium-rod law are reported by the benchmark (bench/run.sh soil)
// and discussed in docs/notes/v4_column_runout.md.
TEST(V4ColumnCollapse, CollapsesToRestKeepingThePlateau) {
  const auto r = run_scene("scenes/column_collapse_bui2008.yaml",
                           {"resolution.dx=0.005", "run.end_time=0.6", "run.output_interval=0"}, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const auto c = column_stress(r);
  EXPECT_LT(c.max_speed, 0.01) << "the deposit comes to rest";
  const auto& height = r.series("height");
  EXPECT_NEAR(height.values.back(), kH0, 0.05 * kH0) << "plateau height (target: within 5 %)";
  const auto& runout = r.series("runout");
  const double final_runout = runout.values[runout.values.size() - 2];  // front_x of the last row
  EXPECT_GT(final_runout, 0.3);
  EXPECT_LT(final_runout, 0.5);
  // The deposit's edge at 5 % of H0 lies inside the chain of single particles the outermost
  // one leads (a regression band round the 0.39 m of Δx = 5 and 4 mm; the bench reports its
  // error against the laws).
  const auto& edge = r.series("deposit_edge");
  const double final_edge = edge.values[edge.values.size() - 2];
  EXPECT_NEAR(final_edge, 0.39, 0.03);
  EXPECT_LT(final_edge, final_runout - 0.03);
  // The energy went somewhere: at rest, almost no kinetic energy is left.
  EXPECT_LT(r.series("soil_energy").values.back(), 1e-3);
  const auto& energy = r.series("energy");  // rows of (kinetic, potential, total)
  const double released = energy.values.back() / energy.values[2];
  constexpr double kSphinxsysFraction = 13.803163093456046 / 19.991999999999962;
  EXPECT_NEAR(released, kSphinxsysFraction, 0.08 * kSphinxsysFraction) << "energy left at rest, E/E0";
  std::printf("V4 coarse: run-out %.3f m (deposit edge %.3f m), E/E0 %.4f (SPHinXsys %.4f)\n", final_runout,
              final_edge, released, kSphinxsysFraction);
}

// The density floor (soil_density_floor.hpp) holds the thinning tail of a collapsing column:
// its lead particles thin to 0.53–0.6 ρₛ₀ by 0.15 s (docs/notes/v4_column_runout.md), so a floor at 0.7 must
// catch them, and with the floor off they must fall below it (else the test could not fail).
TEST(SoilDensityFloorInARun, HoldsTheCollapsingColumnsThinningTail) {
  auto lowest_ratio = [](const std::string& floor) {
    const auto r = run_scene("scenes/column_collapse_bui2008.yaml",
                             {"resolution.dx=0.005", "run.end_time=0.15", "run.output_interval=0",
                              "numerics.soil_density_floor=" + floor}, 2);
    EXPECT_EQ(r.outcome.status, sim::RunStatus::Completed);
    const auto& st = r.sim->particles();
    const double* rho = st.f64(Field::Density);
    const auto* phase = st.u8(Field::Phase);
    double lowest = 1e9;
    for (std::size_t i = 0; i < st.size(); ++i) {
      if (phase[i] == kSoil) lowest = std::min(lowest, rho[i] / 2040.0);
    }
    return lowest;
  };
  const double off = lowest_ratio("0"), on = lowest_ratio("0.7");
  std::printf("lowest soil density: %.3f rho0 without the floor, %.3f with it at 0.7\n", off, on);
  EXPECT_LT(off, 0.7);
  EXPECT_GE(on, 0.7 - 1e-12);
}

// The lowest soil particle beyond x (the cantilever's tip).
double lowest_soil_beyond(const SceneRun& r, double x_min) {
  const auto& st = r.sim->particles();
  const auto* x = st.vec(Field::Position);
  const auto* phase = st.u8(Field::Phase);
  double lowest = 1e9;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (phase[i] == kSoil && x[i][0] > x_min) lowest = std::min(lowest, x[i][1]);
  }
  return lowest;
}

// Hard case H7 with tension. Here, not with the other hard cases, because its three runs at
// Δx = 5 mm take half a minute in release (33 s), many times that under the sanitizers.
TEST(SoilValidation, H7CohesiveCantileverHoldsItsBendingWithoutTensileClumping) {
  // Tension in cohesive soil: the top of an overhanging slab (tests/scenes/cohesive_cantilever.yaml,
  // σ ≈ 2.5 kPa, elastic sag 0.01 mm). Its tip starts 0.1025 m up. The defaults for cohesive
  // soil (consistent stress diffusion, artificial stress) hold it; each one is shown needed.
  const std::string scene = "tests/scenes/cohesive_cantilever.yaml";
  const double tip0 = 0.1 + 0.0025, dx = 0.005;
  const auto r = run_scene(scene, {}, 2);
  expect_completed_inside(r);
  EXPECT_TRUE(r.config.plan.soil_consistent_diffusion);
  EXPECT_TRUE(r.config.plan.soil_artificial_stress);
  EXPECT_LT(tip0 - lowest_soil_beyond(r, 0.14), 0.001) << "the tip holds (0.6 mm measured over 0.5 s)";
  EXPECT_GT(min_soil_spacing(r), 0.8 * dx) << "no tensile clumping";
  EXPECT_LT(column_stress(r).max_speed, 0.02);

  // The plain diffusion relaxes the bending stress at the free surfaces: the slab creeps
  // (4.5 mm by 0.5 s, and it keeps going).
  const auto plain = run_scene(scene, {"numerics.stress_regularisation=STRESS_REGULARISATION_DIFFUSION"}, 2);
  EXPECT_GT(tip0 - lowest_soil_beyond(plain, 0.14), 0.003) << "the plain diffusion lets a cantilever creep";

  // Without the artificial stress the tension clumps the particles and the overhang breaks off.
  const auto bare = run_scene(scene, {"numerics.artificial_stress=false"}, 2);
  EXPECT_LT(min_soil_spacing(bare), 0.6 * dx) << "tensile instability without the artificial stress";
  EXPECT_GT(tip0 - lowest_soil_beyond(bare, 0.14), 0.02) << "the overhang breaks off";
}

}  // namespace
}  // namespace landslide::testing

// Water validation cases V1, V2, V3, V6, V11 and hard case H6 at coarse resolution, against the
// analytic solutions, the reference data and two peer simulations in tests/data. The fine
// versions are in bench/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "reference_data.hpp"
#include "scene_run.hpp"

namespace landslide::testing {
namespace {

using sph::Field;

constexpr std::uint8_t kWater = 0;

struct HydrostaticCheck {
  double l2_error = 0.0;  // of ρ0 g H, below the top 2h
  double max_speed = 0.0;
  bool all_inside = true;
};

HydrostaticCheck check_hydrostatic(const SceneRun& r, double depth) {
  const auto& st = r.sim->particles();
  const auto* x = st.vec(Field::Position);
  const auto* v = st.vec(Field::Velocity);
  const double* p = st.f64(Field::Pressure);
  const auto* phase = st.u8(Field::Phase);
  const double rho_g = r.config.water.rho0 * 9.81;
  HydrostaticCheck c;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (phase[i] != kWater) continue;
    c.max_speed = std::max(c.max_speed, v[i].norm());
    c.all_inside = c.all_inside && x[i][0] > r.config.domain_lo[0] && x[i][0] < r.config.domain_hi[0] &&
                   x[i][1] > r.config.domain_lo[1] && x[i][1] < r.config.domain_hi[1];
    if (x[i][1] > depth - 2.0 * r.config.h) continue;
    const double e = p[i] - rho_g * (depth - x[i][1]);
    sum += e * e;
    ++n;
  }
  c.l2_error = std::sqrt(sum / n) / (rho_g * depth);
  return c;
}

// V1: still water stays hydrostatic. Coarse: H/dx = 25, to t = 10 sqrt(H/g).
TEST(V1Hydrostatic, PressureStaysHydrostaticAndWaterAtRest) {
  const auto r = run_scene("scenes/hydrostatic_tank.yaml", {"resolution.dx=0.02", "run.output_interval=0"});
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const auto c = check_hydrostatic(r, 0.5);
  std::printf("V1: L2 pressure error %.4f of rho g H, max speed %.2e sqrt(gH)\n", c.l2_error,
              c.max_speed / std::sqrt(9.81 * 0.5));
  // CASES.md's targets at this coarse resolution already.
  EXPECT_LT(c.l2_error, 0.005) << "pressure error, fraction of rho g H";
  EXPECT_LT(c.max_speed, 1e-3 * std::sqrt(9.81 * 0.5));
  EXPECT_TRUE(c.all_inside);
  const auto& p = r.series("p_bottom");
  EXPECT_NEAR(p.values.back(), 1000 * 9.81 * 0.48, 0.02 * 1000 * 9.81 * 0.5);
}

// H6: the same tank left alone for 100 sqrt(H/g) drifts no further than V1 allows.
TEST(H6LongRest, NoDriftOver100CharacteristicTimes) {
  const double depth = 0.1;
  const auto r = run_scene("tests/scenes/h6_long_rest.yaml", {});
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const auto c = check_hydrostatic(r, depth);
  std::printf("H6: L2 pressure error %.4f of rho g H, max speed %.2e sqrt(gH)\n", c.l2_error,
              c.max_speed / std::sqrt(9.81 * depth));
  // V1's bounds, the pressure's loosened to 1 % for this tank's 10 particles of depth.
  EXPECT_LT(c.l2_error, 0.01);
  EXPECT_LT(c.max_speed, 1e-3 * std::sqrt(9.81 * depth));
  EXPECT_TRUE(c.all_inside);
  // Energy stays bounded: after the lattice's first settling, no drift in either direction.
  const auto& e = r.series("energy");
  const std::size_t rows = e.t.size();
  const double first = e.values[2], middle = e.values[3 * (rows / 2) + 2], last = e.values[3 * (rows - 1) + 2];
  EXPECT_NEAR(last / first, 1.0, 0.01);
  EXPECT_NEAR(last / middle, 1.0, 0.002);
}

// V2: Martin & Moyce (1952) surge front, coarse 2a/dx = 28, read as it stands and with the
// model run later by 0.175 in T, the release delay that Lethe's dam-break example adds to its
// simulated time before comparing (OpenFOAM's interFoam, scored so, reads 3.0 % mean).
TEST(V2MartinMoyce, SurgeFrontFollowsTheExperiment) {
  const auto r = run_scene("scenes/dam_break_martin_moyce.yaml", {"resolution.dx=0.004", "run.output_interval=0"});
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const auto ref = read_csv(source_path("tests/data/martin_moyce_1952_surge_front.csv"));
  const auto& front = r.series("front");
  const double a = 0.05715, scale = std::sqrt(2.0 * 9.81 / a);
  std::vector<double> t_star, z;
  for (std::size_t k = 0; k < front.t.size(); ++k) {
    t_star.push_back(front.t[k] * scale);
    z.push_back(front.values[k] / a);
  }
  struct Score {
    double mean = 0.0, worst = 0.0;
  };
  const auto score = [&](double release_delay) {
    Score s;
    for (std::size_t k = 0; k < ref.columns[0].size(); ++k) {
      const double model = interpolate(t_star, z, ref.columns[0][k] - release_delay);
      const double e = std::abs(model - ref.columns[1][k]) / ref.columns[1][k];
      s.mean += e / static_cast<double>(ref.columns[0].size());
      s.worst = std::max(s.worst, e);
    }
    return s;
  };
  const Score raw = score(0.0), released = score(0.175);
  RecordProperty("mean_error", std::to_string(raw.mean));
  RecordProperty("max_error", std::to_string(raw.worst));
  RecordProperty("mean_error_release_corrected", std::to_string(released.mean));
  // Measured at this resolution: 6.4 % mean, 9.4 % max as it stands (the fine target, 3 % / 6 %
  // at 2a/dx ≥ 50, is not met: see docs/notes/v2_martin_moyce_front.md), 3.2 % mean with the
  // release delay (3.2 % at 2a/dx = 57). Over-damped water (water.viscosity.alpha=1) reads 7.5 % / 13.9 % and 13.3 %
  // with the delay: the max bound fails it narrowly, the release-corrected one by far.
  EXPECT_LT(raw.mean, 0.09);
  EXPECT_LT(raw.worst, 0.13);
  EXPECT_LT(released.mean, 0.05);
}

// V3: Buchner (2002) wall pressure at P1, coarse H/dx = 30. P1 is the scene's sensor face
// (0.07–0.16 m, its top at the experimental sensor's centre; a contested length, see the
// scene's header and docs/notes/v3_buchner_p1.md).
// One coarse run, H/dx = 30, serves both V3 tests.
const SceneRun& buchner_coarse() {
  static const SceneRun run = run_scene("scenes/dam_break_buchner.yaml", {"resolution.dx=0.02", "run.output_interval=0",
                                                                          "run.end_time=1.45", "run.sample_interval=0.002"});
  return run;
}

TEST(V3Buchner, ImpactTimeAndPressureAtP1) {
  const auto& r = buchner_coarse();
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const auto& p1 = r.series("P1");
  const double h = 0.6, ts = std::sqrt(9.81 / h), ps = 1000 * 9.81 * h;
  double impact = -1, peak = 0, plateau_sum = 0;
  int plateau_n = 0;
  for (std::size_t k = 0; k < p1.t.size(); ++k) {
    const double t = p1.t[k] * ts, p = p1.values[k] / ps;
    if (impact < 0 && p > 0.05) impact = t;
    if (t < 3.2) peak = std::max(peak, p);
    if (t >= 3.2 && t <= 5.3) {
      plateau_sum += p;
      ++plateau_n;
    }
  }
  const double plateau = plateau_sum / plateau_n;
  RecordProperty("impact", std::to_string(impact));
  RecordProperty("plateau", std::to_string(plateau));
  // Measured here: impact 2.48, plateau 0.570 (+6 %). Bands: impact within 0.1 of 2.45 and the
  // plateau within 15 % of 0.535 (the fine target is 10 %, bench/ reports it), and a real
  // impact peak. Without density diffusion the plateau reads 0.336 and fails.
  EXPECT_NEAR(impact, 2.45, 0.1);
  EXPECT_NEAR(plateau, 0.535, 0.15 * 0.535);
  EXPECT_GT(peak, 0.4);
}

// The same dam break against two peer simulations, where the model can be held to a few
// percent: the pressure at the experimental sensor's height, 0.16 m, against De Courcy et al.'s
// (2024) δ-SPH at H/dx = 400, and the surge front and the P1 face's pressure against
// TrixiParticles.jl's weakly compressible SPH at H/dx = 80 (tests/data, with their sources).
// Coarse H/dx = 30.
TEST(V3Buchner, WallPressureAndFrontAgreeWithPeerSimulations) {
  const auto& r = buchner_coarse();
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const double h = 0.6, ts = std::sqrt(9.81 / h), ps = 1000 * 9.81 * h;
  // A pressure record's mean over 3.2–5.3 in t·sqrt(g/H), the span V3 scores, on a grid of
  // 0.01: the model's and a peer's records are sampled differently.
  auto plateau = [](const std::vector<double>& t, const std::vector<double>& p, double t_scale, double p_scale) {
    std::vector<double> t_star, p_star;
    for (std::size_t k = 0; k < t.size(); ++k) {
      t_star.push_back(t[k] * t_scale);
      p_star.push_back(p[k] / p_scale);
    }
    double sum = 0.0;
    int n = 0;
    for (double at = 3.2; at <= 5.3 + 1e-9; at += 0.01, ++n) sum += interpolate(t_star, p_star, at);
    return sum / n;
  };

  const auto de_courcy = read_csv(source_path("tests/data/de_courcy_2024_pressure_0p16m.csv"));
  const double model = plateau(r.series("P1_centre").t, r.series("P1_centre").values, ts, ps);
  const double peer = plateau(de_courcy.columns[0], de_courcy.columns[1], 1.0, 1.0);
  // The scene's P1 face (0.07–0.16 m) against TrixiParticles' reading of the same face.
  const auto trixi_face = read_csv(source_path("tests/data/trixiparticles_dam_break_p1_face_h80.csv"));
  const double model_face = plateau(r.series("P1").t, r.series("P1").values, ts, ps);
  const double peer_face = plateau(trixi_face.columns[0], trixi_face.columns[1], ts, ps);

  const auto trixi = read_csv(source_path("tests/data/trixiparticles_dam_break_front_h80.csv"));
  const auto& front = r.series("front");
  double front_worst = 0.0;
  for (std::size_t k = 1; k < trixi.columns[0].size(); ++k) {
    const double x = interpolate(front.t, front.values, trixi.columns[0][k]);
    front_worst = std::max(front_worst, std::abs(x - trixi.columns[1][k]) / trixi.columns[1][k]);
  }
  RecordProperty("pressure_at_0.16m", std::to_string(model));
  RecordProperty("de_courcy_pressure_at_0.16m", std::to_string(peer));
  RecordProperty("front_worst_vs_trixiparticles", std::to_string(front_worst));
  RecordProperty("p1_face", std::to_string(model_face));
  RecordProperty("trixiparticles_p1_face", std::to_string(peer_face));
  // Measured here: 0.365 against 0.371 (−1.7 %; −0.6 and −3.3 % at H/dx = 60 and 120 in
  // bench/results/water_peers.md), and the front within 2.8 % of TrixiParticles' at every
  // 0.02 s until it reaches the wall (1.1 and 0.7 % at H/dx = 60 and 120).
  // Buchner's measurement at that height reads 0.54: neither simulation reaches it. Without
  // density diffusion the pressure there reads 0.233 (−37 %) and the front strays 4.9 %: both fail.
  // The face: 0.568 against 0.574 (−1.0 %); without density diffusion it reads 0.336.
  EXPECT_NEAR(model, peer, 0.10 * peer);
  EXPECT_LT(front_worst, 0.04);
  EXPECT_NEAR(model_face, peer_face, 0.05 * peer_face);
}

// V6: a solitary wave keeps its amplitude and celerity. Coarse: h = 0.2 m, h/dx = 10, A/h = 0.2,
// Wendland C2 (the scene's), over 10h of travel, against V6's own targets (5 %, 3 %). The laid
// wave adjusts over its first 5h at this spacing (g2 reads its crest early and 7 % low), so the
// celerity is taken from g3 to g5. Measured: a5/a = 1.01, celerity −1.2 %.
TEST(V6SolitaryWave, AmplitudeAndCelerity) {
  const auto r = run_scene("tests/scenes/solitary_coarse.yaml", {});
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const double a = 0.04, c = std::sqrt(9.81 * (0.2 + a));
  // A gauge's crest and its time.
  auto crest = [&](const std::string& name, double* t_peak) {
    const auto& s = r.series(name);
    double best = -1e9;
    for (std::size_t k = 0; k < s.t.size(); ++k) {
      if (s.values[k] > best) {
        best = s.values[k];
        *t_peak = s.t[k];
      }
    }
    return best;
  };
  double t3 = 0, t5 = 0;
  const double a3 = crest("g3", &t3);
  const double a5 = crest("g5", &t5);
  const double celerity = (5.0 - 4.0) / (t5 - t3);
  RecordProperty("celerity_ratio", std::to_string(celerity / c));
  RecordProperty("amplitude_ratio", std::to_string(a5 / a));
  EXPECT_NEAR(celerity / c, 1.0, 0.03);
  EXPECT_NEAR(a5 / a, 1.0, 0.05);
  EXPECT_NEAR(a5 / a3, 1.0, 0.05);
}

// V11: Lobovský et al. (2014), H = 300 mm, coarse H/dx = 30 to t·sqrt(g/H) = 2.86: the surge
// reaches the far wall when the experiment's does. The impact (p/(ρgH) first above 0.1) at
// the 3 mm sensor against their digitised curve (2.427), at 15 mm inside the rise of the band
// of their repeats (its 97.5 % and 2.5 % curves pass 0.1 at 2.433 and 2.487), each with 0.03
// for the coarse spacing. Measured here: 2.451 at both; 2.416 and 2.419 at H/dx = 60
// (bench/v11_lobovsky.py). Over-damped water (`water.viscosity.alpha=1`) has not arrived yet.
// The front's speed and the plateau are reported by the bench, not gated (docs/notes/v11_lobovsky.md).
TEST(V11Lobovsky, SurgeReachesTheWallWhenTheExperimentsDoes) {
  const auto r = run_scene("scenes/dam_break_lobovsky.yaml", {"resolution.dx=0.01", "run.end_time=0.5",
                                                             "run.output_interval=0"});
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << r.outcome.diagnostic->message();
  const double h = 0.3, ts = std::sqrt(9.81 / h), ps = 1000 * 9.81 * h;
  auto impact = [&](const std::string& sensor) {
    const auto& s = r.series(sensor);
    for (std::size_t k = 0; k < s.t.size(); ++k) {
      if (s.values[k] / ps > 0.1) return s.t[k] * ts;
    }
    return -1.0;
  };
  const double at3 = impact("s3mm"), at15 = impact("s15mm");
  RecordProperty("impact_3mm", std::to_string(at3));
  RecordProperty("impact_15mm", std::to_string(at15));
  EXPECT_NEAR(at3, 2.427, 0.03);
  EXPECT_GT(at15, 2.433 - 0.03);
  EXPECT_LT(at15, 2.487 + 0.03);
}

}  // namespace
}  // namespace landslide::testing

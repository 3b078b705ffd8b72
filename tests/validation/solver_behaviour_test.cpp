// Properties of the solver as a program: resumed runs equal continuous ones bit for bit,
// results do not depend on the thread count, the guard stops blow-ups with a diagnostic,
// the files are laid out as documented, and the 3D build runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <filesystem>

#include "io/hdf5.hpp"
#include "io/result_reader.hpp"
#include "io/run_files.hpp"
#include "run/run.hpp"
#include "scene/particle_layout.hpp"
#include "scenefile/scenario_record.hpp"
#include "scenefile/scene_file.hpp"
#include "scene_run.hpp"

namespace landslide::testing {
namespace {

namespace fs = std::filesystem;
using sph::Field;

const std::vector<std::string> kCoarseDamBreak = {"resolution.dx=0.004", "run.end_time=0.06",
                                                  "run.output_interval=0"};

void expect_identical_state(const sim::Simulation<2>& a, const sim::Simulation<2>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.dt(), b.dt());
  for (const auto& spec : sph::kFieldTable) {
    if (!spec.checkpoint || !a.particles().has(spec.field)) continue;
    const std::size_t bytes = a.size() * sph::ParticleStore<2>::bytes_per_particle(spec);
    EXPECT_EQ(std::memcmp(a.particles().raw(spec.field), b.particles().raw(spec.field), bytes), 0) << spec.name;
  }
}

class StopAfter final : public run::Observer<2> {
 public:
  StopAfter(const sim::Simulation<2>& s, double t) : sim_(s), t_(t) {}
  bool should_stop() override { return sim_.time() >= t_; }

 private:
  const sim::Simulation<2>& sim_;
  double t_;
};

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("landslide_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

io::RunMetadata metadata() {
  io::RunMetadata m;
  m.scenario.json = "{\"name\":\"test\"}";
  m.scenario.name = "test";
  m.solver_version = "test";
  return m;
}

// Runs a scene continuously and again interrupted at t_stop and resumed from the checkpoint;
// the two end states and the named probe's series must be identical.
// `start` changes the prepared state of both runs before they start (the resumed run takes
// its state from the checkpoint).
void expect_resume_bit_for_bit(const std::string& scene, const std::vector<std::string>& overrides, double t_stop,
                               const std::string& probe, const std::string& tag,
                               const std::function<void(SceneRun&)>& start = [](SceneRun&) {}) {
  const fs::path dir = temp_dir(tag);
  auto continuous = prepare_scene(scene, overrides, 2);
  start(continuous);
  run::Observer<2> quiet;
  continuous.outcome = run::loop(*continuous.sim, *continuous.probes, static_cast<io::Writer<2>*>(nullptr), quiet);
  ASSERT_EQ(continuous.outcome.status, sim::RunStatus::Completed);

  // Interrupted at t_stop: the stop writes a checkpoint.
  auto first = prepare_scene(scene, overrides, 2);
  start(first);
  io::RunFiles<2> files((dir / "r.h5").string(), metadata());
  StopAfter stop(*first.sim, t_stop);
  const auto stopped = run::loop(*first.sim, *first.probes, &files, stop);
  ASSERT_EQ(stopped.status, sim::RunStatus::Stopped);
  ASSERT_TRUE(fs::exists(files.checkpoint_path()));

  auto resumed = prepare_scene(scene, overrides, 2);
  io::restore_checkpoint(files.checkpoint_path(), metadata(), *resumed.sim, *resumed.probes);
  EXPECT_EQ(resumed.sim->step_count(), first.sim->step_count());
  EXPECT_EQ(resumed.sim->drained_count(), first.sim->drained_count());
  std::printf("stopped after step %lld (%lld trades of trapped water); the continuous run made %lld\n",
              static_cast<long long>(first.sim->step_count()), static_cast<long long>(first.sim->drained_count()),
              static_cast<long long>(continuous.sim->drained_count()));
  ASSERT_EQ(run::loop(*resumed.sim, *resumed.probes, &files, quiet).status, sim::RunStatus::Completed);

  expect_identical_state(*continuous.sim, *resumed.sim);
  EXPECT_EQ(continuous.sim->drained_count(), resumed.sim->drained_count());
  const auto& a = continuous.series(probe);
  const auto& b = resumed.series(probe);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.values, b.values);
  fs::remove_all(dir);
}

TEST(Checkpoint, ResumedRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 0.03, "front", "checkpoint");
}

// The soil's stress, plastic strain and wall data are part of the state too.
TEST(Checkpoint, ResumedSoilRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("scenes/column_collapse_bui2008.yaml",
                            {"resolution.dx=0.01", "run.end_time=0.06", "run.output_interval=0"}, 0.03, "runout",
                            "checkpoint_soil");
}

// With the coupling, the soil's wall pressure comes from the last step's acceleration: it is
// part of the checkpointed state. The slide meets the water at t ≈ 0.11 s.
const std::vector<std::string> kCoarseFastSlide = {"resolution.dx=0.04", "run.end_time=0.2", "run.output_interval=0"};

TEST(Checkpoint, ResumedCoupledRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("scenes/fast_slide_subaerial.yaml", kCoarseFastSlide, 0.15, "g1", "checkpoint_coupled");
}

// The seepage coupling's porosity, drag rates and pore pressure are recomputed at every
// evaluation; its partial densities are state. Its water enters the slide from t ≈ 0.11 s.
const std::vector<std::string> kCoarseSeepageFastSlide = {
    "resolution.dx=0.04", "run.end_time=0.2", "run.output_interval=0", "numerics.coupling=COUPLING_SEEPAGE",
    "slides[0].drucker_prager.porosity=0.39", "slides[0].drucker_prager.grain_diameter=0.004"};

TEST(Checkpoint, ResumedSeepageRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("scenes/fast_slide_subaerial.yaml", kCoarseSeepageFastSlide, 0.15, "g1",
                            "checkpoint_seepage");
}

// The XSPH velocity of the last evaluation drives the next drift: it is state.
std::vector<std::string> with_xsph(std::vector<std::string> overrides) {
  overrides.push_back("numerics.xsph_epsilon=0.5");
  return overrides;
}

TEST(Checkpoint, ResumedXsphRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("scenes/fast_slide_subaerial.yaml", with_xsph(kCoarseFastSlide), 0.15, "g1",
                            "checkpoint_xsph");
}

// The interface separation's gate reads the water's share of soil from the last evaluation:
// it is state. In the slow slide at Δx = 4 cm water starts to cross into the soil by 0.6 s.
std::vector<std::string> with_separation(std::vector<std::string> overrides) {
  overrides.push_back("numerics.interface_separation=1");
  return overrides;
}
const std::vector<std::string> kCoarseSlowSlide = {"resolution.dx=0.04", "run.end_time=0.82", "run.output_interval=0"};

TEST(Checkpoint, ResumedSeparatedRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("scenes/slow_slide_submerged.yaml", with_separation(kCoarseSlowSlide), 0.8,
                            "g_above_slide", "checkpoint_separation");
}

// The drainage of trapped water reads the water's shares and moves particles: a run stopped
// while a planted pocket drains (five trades, one a step from the first; stopped after three) resumes
// into the continuous one.
TEST(Checkpoint, ResumedDrainingRunEqualsContinuousRunBitForBit) {
  expect_resume_bit_for_bit("tests/scenes/submerged_heap.yaml", {"run.end_time=0.01", "numerics.interface_drainage=true"},
                            0.0002, "water_in_heap",
                            "checkpoint_drainage",
                            [](SceneRun& r) { plant_water_pocket(r, {1.01, 0.09}, {0.21, 0.09}); });
}

TEST(Checkpoint, RefusesAnotherScenario) {
  const fs::path dir = temp_dir("checkpoint_other");
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 2);
  io::RunFiles<2> files((dir / "r.h5").string(), metadata());
  files.checkpoint(*r.sim, *r.probes);
  io::RunMetadata other = metadata();
  other.scenario.json = "{\"name\":\"other\"}";
  EXPECT_THROW(io::restore_checkpoint(files.checkpoint_path(), other, *r.sim, *r.probes), std::runtime_error);
  fs::remove_all(dir);
}

// The metadata the solver and the daemon write for a bundled scene with these overrides.
io::RunMetadata scene_metadata(const std::string& scene, const std::vector<std::string>& overrides, const SceneRun& r) {
  const auto loaded = scenefile::load_scene_file(source_path(scene), overrides);
  return run::run_metadata(scenefile::scenario_record(loaded.scenario), scenefile::to_scene(loaded.scenario),
                           r.config);
}

// A checkpoint resumes under a scenario that differs from its own only in the run's end time
// and output: the run stopped at 0.03 s of a run to 0.04 s without snapshots goes on to 0.06 s
// with a snapshot every 0.01 s, and lands where one run to 0.06 s does. Any other change is
// refused, the fields that may differ named.
TEST(Checkpoint, ResumesToALaterEndWithOtherSnapshotsButNotUnderOtherPhysics) {
  const std::string scene = "scenes/dam_break_martin_moyce.yaml";
  const std::vector<std::string> shorter = {"resolution.dx=0.004", "run.end_time=0.04", "run.output_interval=0"};
  const std::vector<std::string> longer = {"resolution.dx=0.004", "run.end_time=0.06", "run.output_interval=0.01"};
  const fs::path dir = temp_dir("checkpoint_run_on");
  auto continuous = prepare_scene(scene, longer, 2);
  run::Observer<2> quiet;
  ASSERT_EQ(run::loop(*continuous.sim, *continuous.probes, static_cast<io::Writer<2>*>(nullptr), quiet).status,
            sim::RunStatus::Completed);

  auto first = prepare_scene(scene, shorter, 2);
  io::RunFiles<2> files((dir / "r.h5").string(), scene_metadata(scene, shorter, first));
  StopAfter stop(*first.sim, 0.03);
  ASSERT_EQ(run::loop(*first.sim, *first.probes, &files, stop).status, sim::RunStatus::Stopped);

  std::vector<std::string> other_physics = longer;
  other_physics.push_back("numerics.cfl=0.15");
  auto refused = prepare_scene(scene, other_physics, 2);
  try {
    io::restore_checkpoint(files.checkpoint_path(), scene_metadata(scene, other_physics, refused), *refused.sim,
                           *refused.probes);
    ADD_FAILURE() << "a checkpoint resumed under another CFL number";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("only run.end_time, run.output_interval"), std::string::npos) << e.what();
  }

  auto resumed = prepare_scene(scene, longer, 2);
  const auto resumed_metadata = scene_metadata(scene, longer, resumed);
  io::RunFiles<2> more((dir / "more.h5").string(), resumed_metadata);
  io::restore_checkpoint(files.checkpoint_path(), resumed_metadata, *resumed.sim, *resumed.probes);
  ASSERT_EQ(run::loop(*resumed.sim, *resumed.probes, &more, quiet).status, sim::RunStatus::Completed);
  expect_identical_state(*continuous.sim, *resumed.sim);
  EXPECT_EQ(continuous.series("front").values, resumed.series("front").values);
  EXPECT_TRUE(fs::exists(dir / "more.h5.snapshots" / "snap_00004.h5"));  // t = 0.04 s, after the resume
  EXPECT_FALSE(fs::exists(dir / "more.h5.snapshots" / "snap_00002.h5"));  // before it: not rewritten
  fs::remove_all(dir);
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
  const std::vector<std::string> short_run = {"resolution.dx=0.004", "run.end_time=0.02", "run.output_interval=0"};
  const auto one = run_scene("scenes/dam_break_martin_moyce.yaml", short_run, 1);
  const auto two = run_scene("scenes/dam_break_martin_moyce.yaml", short_run, 2);
  expect_identical_state(*one.sim, *two.sim);
}

TEST(Determinism, SoilIsIdenticalOnOneAndTwoThreads) {
  const std::vector<std::string> short_run = {"resolution.dx=0.01", "run.end_time=0.03", "run.output_interval=0"};
  const auto one = run_scene("scenes/column_collapse_bui2008.yaml", short_run, 1);
  const auto two = run_scene("scenes/column_collapse_bui2008.yaml", short_run, 2);
  expect_identical_state(*one.sim, *two.sim);
}

TEST(Determinism, CoupledRunIsIdenticalOnOneAndTwoThreads) {
  const auto one = run_scene("scenes/fast_slide_subaerial.yaml", kCoarseFastSlide, 1);
  const auto two = run_scene("scenes/fast_slide_subaerial.yaml", kCoarseFastSlide, 2);
  expect_identical_state(*one.sim, *two.sim);
}

TEST(Determinism, XsphRunIsIdenticalOnOneAndTwoThreads) {
  const auto one = run_scene("scenes/fast_slide_subaerial.yaml", with_xsph(kCoarseFastSlide), 1);
  const auto two = run_scene("scenes/fast_slide_subaerial.yaml", with_xsph(kCoarseFastSlide), 2);
  expect_identical_state(*one.sim, *two.sim);
  // And XSPH changes the run: the drift differs from the run without it (XSPH is this scene's
  // default, so that run switches it off).
  std::vector<std::string> without = kCoarseFastSlide;
  without.push_back("numerics.xsph_epsilon=0");
  const auto plain = run_scene("scenes/fast_slide_subaerial.yaml", without, 2);
  const std::size_t bytes = plain.sim->size() * sizeof(sph::Vec<2>);
  EXPECT_NE(std::memcmp(plain.sim->particles().raw(Field::Position), two.sim->particles().raw(Field::Position), bytes), 0);
}

TEST(Determinism, SeepageRunIsIdenticalOnOneAndTwoThreads) {
  const auto one = run_scene("scenes/fast_slide_subaerial.yaml", kCoarseSeepageFastSlide, 1);
  const auto two = run_scene("scenes/fast_slide_subaerial.yaml", kCoarseSeepageFastSlide, 2);
  expect_identical_state(*one.sim, *two.sim);
}

// The freely sliding body sums its particles' water reactions serially, in storage order.
TEST(Determinism, FreelySlidingRigidBodyIsIdenticalOnOneAndTwoThreads) {
  const std::vector<std::string> short_run = {"resolution.dx=0.04", "run.end_time=0.1",
                                              "slides[0].rigid.density=2000"};
  const auto one = run_scene("tests/scenes/rigid_block_buoyancy.yaml", short_run, 1);
  const auto two = run_scene("tests/scenes/rigid_block_buoyancy.yaml", short_run, 2);
  expect_identical_state(*one.sim, *two.sim);
}

// The guard, fed each kind of bad state once: it must stop with the quantity, the particle,
// where and when, never carry on with garbage.
std::size_t first_water(const sim::Simulation<2>& s) {
  const auto* phase = s.particles().u8(Field::Phase);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (phase[i] == static_cast<std::uint8_t>(scene::Phase::Water)) return i;
  }
  return 0;
}

TEST(Guard, NaNVelocityIsNamed) {
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 2);
  ASSERT_FALSE(r.sim->step());
  const std::size_t i = first_water(*r.sim);
  const int id = r.sim->particles().i32(Field::Id)[i];
  r.sim->particles().vec(Field::Velocity)[i][0] = std::nan("");
  const auto d = r.sim->step();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->quantity.rfind("NaN", 0), 0u) << d->message();
  EXPECT_EQ(d->particle, id);
  EXPECT_EQ(d->phase, "water");
  EXPECT_NE(d->message().find("t = "), std::string::npos);
}

TEST(Guard, RunawaySpeedIsNamed) {
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 2);
  const std::size_t i = first_water(*r.sim);
  r.sim->particles().vec(Field::Velocity)[i][1] = 11.0 * r.config.water.c0;
  const auto d = r.sim->step();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->quantity, "runaway speed");
  EXPECT_GT(d->value, 10.0 * r.config.water.c0);
}

TEST(Guard, EscapeThroughTheFloorStopsTheRun) {
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 2);
  const std::size_t i = first_water(*r.sim);
  r.sim->particles().vec(Field::Position)[i][1] = -0.5;  // far below the floor
  const auto d = r.sim->step();
  ASSERT_TRUE(d);
  EXPECT_EQ(d->quantity, "particle escaped through a wall");
  EXPECT_NEAR(d->y, -0.5, 0.01);
}

TEST(Guard, SplashOverTheTopIsRemovedNotFatal) {
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 2);
  const std::size_t i = first_water(*r.sim);
  r.sim->particles().vec(Field::Position)[i][1] = r.config.domain_hi[1] + 0.5;
  EXPECT_FALSE(r.sim->step());
  EXPECT_EQ(r.sim->lost_count(), 1);
  run::Observer<2> quiet;
  EXPECT_EQ(run::loop(*r.sim, *r.probes, static_cast<io::Writer<2>*>(nullptr), quiet).status,
            sim::RunStatus::Completed);
}

// Water thrown over a side wall is out of the tank as soon as it is beyond the side above the
// wall's top, while the grid's padding still holds it: left there it would fall down behind the
// wall and stop the run as an escape through it (the slow slide at ψ = φ under Bui's potential).
TEST(Guard, SplashOverASideWallIsRemovedBeforeItFallsBehindIt) {
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, 2);
  const std::size_t i = first_water(*r.sim);
  const double dx = r.config.dx;
  ASSERT_LE(r.config.side_wall_top[1], r.config.domain_hi[1]);
  auto& x = r.sim->particles().vec(Field::Position)[i];
  x[0] = r.config.domain_hi[0] + 0.5 * dx;  // in the grid's padding, just over the right wall
  x[1] = r.config.side_wall_top[1] + 0.5 * dx;
  r.sim->particles().vec(Field::Velocity)[i] = sph::Vec<2>(0.5, -2.0);  // falling behind it
  const int id = r.sim->particles().i32(Field::Id)[i];
  EXPECT_FALSE(r.sim->step());
  EXPECT_EQ(r.sim->lost_count(), 1);
  // Lost inside the padding, it stays out of the grid: no pair loop may take it for water.
  EXPECT_FALSE(r.sim->step());
  const int* ids = r.sim->particles().i32(Field::Id);
  const std::size_t k = static_cast<std::size_t>(std::find(ids, ids + r.sim->size(), id) - ids);
  ASSERT_LT(k, r.sim->size());
  EXPECT_FALSE(r.sim->in_grid(k));
  run::Observer<2> quiet;
  EXPECT_EQ(run::loop(*r.sim, *r.probes, static_cast<io::Writer<2>*>(nullptr), quiet).status,
            sim::RunStatus::Completed);
}

TEST(ResultFiles, LayoutReadableAsDocumented) {
  const fs::path dir = temp_dir("files");
  auto r = prepare_scene("scenes/dam_break_martin_moyce.yaml",
                         {"resolution.dx=0.004", "run.end_time=0.02", "run.output_interval=0.01"}, 2);
  io::RunFiles<2> files((dir / "r.h5").string(), metadata());
  run::Observer<2> quiet;
  const auto outcome = run::loop(*r.sim, *r.probes, &files, quiet);
  files.write_result(*r.sim, *r.probes, outcome, 0.001);

  auto f = io::open_file_read(files.result_path());
  EXPECT_EQ(io::get_attr_str(f.get(), "format_version"), "landslide-result/1");
  EXPECT_EQ(io::get_attr_str(f.get(), "scenario"), metadata().scenario.json);
  EXPECT_TRUE(io::exists(f.get(), "probes/front/t"));
  EXPECT_TRUE(io::exists(f.get(), "probes/front/value"));
  EXPECT_EQ(io::dataset_rows(f.get(), "probes/energy/value"), io::dataset_rows(f.get(), "probes/energy/t"));
  // Snapshots at t = 0, 0.01, 0.02, reachable through the result file's external links.
  for (const char* k : {"snapshots/0/position", "snapshots/1/pressure", "snapshots/2/velocity"}) {
    EXPECT_TRUE(io::exists(f.get(), k)) << k;
  }
  EXPECT_EQ(io::dataset_rows(f.get(), "snapshots/0/position"), r.sim->size());
  EXPECT_TRUE(fs::exists(dir / "r.xdmf"));
  EXPECT_FALSE(fs::exists(dir / "r.h5.tmp"));
  fs::remove_all(dir);
}

// The daemon reads a finished job's series back through io::ResultReader: every gauge and probe
// comes back as the run held it, a probe's columns included.
TEST(ResultFiles, TheReaderReadsWhatTheWriterWrote) {
  const fs::path dir = temp_dir("reader");
  auto r = prepare_scene("scenes/fast_slide_subaerial.yaml",
                         {"resolution.dx=0.04", "run.end_time=0.05", "run.output_interval=0"}, 2);
  io::RunFiles<2> files((dir / "r.h5").string(), metadata());
  run::Observer<2> quiet;
  files.write_result(*r.sim, *r.probes, run::loop(*r.sim, *r.probes, &files, quiet), 0.001);

  const io::ResultReader reader(files.result_path());
  int gauges = 0, multi_column = 0;
  for (const auto& s : r.probes->series()) {
    const auto kind = s.gauge ? io::SeriesKind::Gauge : io::SeriesKind::Probe;
    ASSERT_TRUE(reader.has(kind, s.name)) << s.name;
    EXPECT_FALSE(reader.has(s.gauge ? io::SeriesKind::Probe : io::SeriesKind::Gauge, s.name)) << s.name;
    const auto stored = reader.series(kind, s.name);
    ASSERT_FALSE(s.t.empty()) << s.name;
    EXPECT_EQ(stored.t, s.t) << s.name;
    EXPECT_EQ(stored.values, s.values) << s.name;
    EXPECT_EQ(stored.columns, static_cast<std::size_t>(s.columns)) << s.name;
    gauges += s.gauge;
    multi_column += s.columns > 1;
  }
  EXPECT_EQ(gauges, 4);
  EXPECT_GE(multi_column, 1);
  EXPECT_FALSE(reader.has(io::SeriesKind::Gauge, "no_such_gauge"));
  fs::remove_all(dir);
}

// The wave gauge reads as a wave wire does: a body of water thrown over the gauge adds its
// thickness to the still surface below it, where it used to read as the surface itself (a blob
// flying 0.65 m over the fast slide's g2 gave a crest three times the wave's).
double gauge_reading(const SceneRun& r, const std::string& name) {
  probes::ProbeSet<2> probes(r.config);
  probes.sample_due(*r.sim);
  for (const auto& s : probes.series()) {
    if (s.name == name) return s.values.at(0);
  }
  throw std::runtime_error("no gauge " + name);
}

TEST(Gauge, AirborneWaterAddsItsThicknessToTheStillSurface) {
  // 0.6 m of still water on a floor and over a heap of soil up to 0.2 m, Δx = 2 cm.
  auto r = prepare_scene("tests/scenes/submerged_heap.yaml", {});
  const double dx = r.config.dx;
  EXPECT_NEAR(gauge_reading(r, "beside_heap"), 0.0, 0.25 * dx);
  EXPECT_NEAR(gauge_reading(r, "above_heap"), 0.0, 0.25 * dx);  // the column stands on the soil

  // Lift a 0.1 m square of water from the far end of the tank to 0.2–0.3 m above the surface,
  // centred over the gauge at x = 0.3 m.
  auto* x = r.sim->particles().vec(Field::Position);
  const auto* phase = r.sim->particles().u8(Field::Phase);
  int moved = 0;
  for (std::size_t i = 0; i < r.sim->size(); ++i) {
    if (phase[i] != static_cast<std::uint8_t>(scene::Phase::Water)) continue;
    if (x[i][0] > 1.74 && x[i][0] < 1.86 && x[i][1] > 0.3 && x[i][1] < 0.4) {
      x[i] += sph::Vec<2>(-1.5, 0.5);
      ++moved;
    }
  }
  ASSERT_EQ(moved, 30);
  const double eta = gauge_reading(r, "beside_heap");
  std::printf("gauge under a 0.1 m blob 0.2 m over the surface: %.4f m\n", eta);
  EXPECT_NEAR(eta, 0.1, 0.25 * dx);
  EXPECT_NEAR(gauge_reading(r, "above_heap"), 0.0, 0.25 * dx);  // 0.7 m away: unchanged

  // Dropped onto the surface, the same water is part of the column: the surface is its top.
  for (std::size_t i = 0; i < r.sim->size(); ++i) {
    if (x[i][1] > 0.75 && x[i][0] < 0.4 && phase[i] == static_cast<std::uint8_t>(scene::Phase::Water)) {
      x[i][1] -= 0.2;
    }
  }
  EXPECT_NEAR(gauge_reading(r, "beside_heap"), 0.1, 0.25 * dx);
}

// A pressure sensor of finite size reads the mean over its face, a dry part of the face reading
// 0 as a transducer does in air. Hydrostatic water at t = 0, ρ g (H − y) with H = 0.5 m.
TEST(PressureProbe, SensorFaceReadsTheMeanOverItsLength) {
  auto r = prepare_scene("tests/scenes/pressure_faces.yaml", {});
  const double rho_g = 1000.0 * 9.81;
  probes::ProbeSet<2> probes(r.config);
  probes.sample_due(*r.sim);
  auto reading = [&](const std::string& name) {
    for (const auto& s : probes.series()) {
      if (s.name == name) return s.values.at(0);
    }
    throw std::runtime_error("no probe " + name);
  };
  // A face wholly under water, 0.1–0.3 m: the mean of a linear profile, its centre's value.
  EXPECT_NEAR(reading("point"), rho_g * 0.3, 0.01 * rho_g * 0.3);
  EXPECT_NEAR(reading("under_water"), rho_g * 0.3, 0.01 * rho_g * 0.3);
  // 0.3–0.7 m, the upper half in air: (1/0.4) ∫ ρ g (0.5 − y) dy over 0.3–0.5 = ρ g · 0.05.
  // The kernel smears the surface over its reach 2h, which adds at most ρ g (2h)² / (2 · 0.4);
  // averaging only the wet points would read about 0.1 ρ g, twice as much.
  const double reach = 2.0 * r.config.h;
  EXPECT_GT(reading("half_out"), rho_g * 0.05);
  EXPECT_LT(reading("half_out"), rho_g * (0.05 + reach * reach / 0.8));
  EXPECT_NEAR(reading("speed_face"), 0.0, 1e-12);  // still water
}

// A front probe reads the soil's outermost edge the way its front advances (half a spacing
// beyond the outermost particle centre), and the speed of the soil there in that direction.
// The heap is symmetric about x = 1 m; every soil particle is given u = −0.3 m/s, so the left
// front advances at 0.3 m/s and the right one recedes.
TEST(FrontProbe, ReadsTheOutermostSoilInItsDirection) {
  for (const bool leftward : {false, true}) {
    auto r = prepare_scene("tests/scenes/submerged_heap.yaml",
                           leftward ? std::vector<std::string>{"probes[1].front_direction=FRONT_DIRECTION_NEGATIVE_X"}
                                    : std::vector<std::string>{});
    auto* v = r.sim->particles().vec(Field::Velocity);
    const auto* x = r.sim->particles().vec(Field::Position);
    const auto* phase = r.sim->particles().u8(Field::Phase);
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < r.sim->size(); ++i) {
      if (phase[i] != static_cast<std::uint8_t>(scene::Phase::Soil)) continue;
      v[i] = sph::Vec<2>(-0.3, 0.0);
      lo = std::min(lo, x[i][0]);
      hi = std::max(hi, x[i][0]);
    }
    ASSERT_NEAR(lo + hi, 2.0, 1e-9);  // the heap's ends mirror each other
    probes::ProbeSet<2> probes(r.config);
    probes.sample_due(*r.sim);
    bool found = false;
    for (const auto& s : probes.series()) {
      if (s.name != "front") continue;
      found = true;
      const double dx = r.config.dx;
      EXPECT_NEAR(s.values.at(0), leftward ? lo - 0.5 * dx : hi + 0.5 * dx, 1e-12) << (leftward ? "-x" : "+x");
      EXPECT_NEAR(s.values.at(1), leftward ? 0.3 : -0.3, 1e-12) << (leftward ? "-x" : "+x");
    }
    EXPECT_TRUE(found);
  }
}

// The front probe's reading (position, speed) of a prepared scene, sampled now.
std::pair<double, double> front_reading(const SceneRun& r) {
  probes::ProbeSet<2> probes(r.config);
  probes.sample_due(*r.sim);
  for (const auto& s : probes.series()) {
    if (s.name == "front") return {s.values.at(0), s.values.at(1)};
  }
  ADD_FAILURE() << "no front probe";
  return {0.0, 0.0};
}

// Given a min_thickness, a front probe reads the deposit's edge: where the heap's flank (a
// triangle 0.2 m high on a 1 m base, its thickness 0.4 (1.5 − x) on the right) is 0.06 m thick,
// x = 1.35 m, or 0.65 m on the left; a chain of single particles running out beyond the toe,
// which moves the outermost particle 0.3 m, leaves it where it was. The soil there moves at
// −0.3 m/s, read in the front's direction.
TEST(FrontProbe, ADepositEdgeIgnoresAChainOfSingleParticles) {
  for (const bool leftward : {false, true}) {
    std::vector<std::string> set = {"probes[1].min_thickness=0.06"};
    if (leftward) set.push_back("probes[1].front_direction=FRONT_DIRECTION_NEGATIVE_X");
    auto r = prepare_scene("tests/scenes/submerged_heap.yaml", set);
    const double dx = r.config.dx, sign = leftward ? -1.0 : 1.0;
    auto* x = r.sim->particles().vec(Field::Position);
    auto* v = r.sim->particles().vec(Field::Velocity);
    const auto* phase = r.sim->particles().u8(Field::Phase);
    for (std::size_t i = 0; i < r.sim->size(); ++i) {
      if (phase[i] == static_cast<std::uint8_t>(scene::Phase::Soil)) v[i] = sph::Vec<2>(-0.3, 0.0);
    }
    const double expected = 1.0 + sign * 0.35;
    const auto [edge, speed] = front_reading(r);
    std::printf("deposit edge %s: %.4f m (flank at 0.06 m thick: %.2f m)\n", leftward ? "-x" : "+x", edge, expected);
    EXPECT_NEAR(edge, expected, 0.5 * dx);
    EXPECT_NEAR(speed, -0.3 * sign, 1e-12);

    // Six particles from the heap's top laid 1.5Δx apart on the floor beyond its toe.
    int moved = 0;
    for (std::size_t i = 0; i < r.sim->size() && moved < 6; ++i) {
      if (phase[i] != static_cast<std::uint8_t>(scene::Phase::Soil) || x[i][1] < 0.17) continue;
      x[i] = sph::Vec<2>(1.0 + sign * (0.5 + 1.5 * dx * (moved + 1)), 0.5 * dx);
      ++moved;
    }
    ASSERT_EQ(moved, 6);
    EXPECT_NEAR(front_reading(r).first, edge, 1e-12);
  }
  const auto edge_at = [](const std::string& thickness) {
    return front_reading(prepare_scene("tests/scenes/submerged_heap.yaml", {"probes[1].min_thickness=" + thickness}));
  };
  // No part of the heap 0.3 m thick: no edge. Any thickness at all: the outermost particle's
  // cell, as the probe without min_thickness reads it (the 3Δx mean would reach further).
  const auto none = edge_at("0.3");
  EXPECT_TRUE(std::isnan(none.first) && std::isnan(none.second));
  EXPECT_NEAR(edge_at("1e-6").first, front_reading(prepare_scene("tests/scenes/submerged_heap.yaml", {})).first,
              1e-12);
}

// The water-in-slide probe counts the water more than Δx inside a slide: none around the heap
// as it is set up; a heap particle 5Δx deep turned into water counts, one on the heap's top
// (water above it) does not, and a window that leaves the deep one out counts nothing; a front
// end hears of it once per doubling of the count, except under the seepage coupling.
TEST(WaterInSlideProbe, CountsOnlyWaterMoreThanDxInside) {
  auto r = prepare_scene("tests/scenes/submerged_heap.yaml", {});
  auto probe_reads = [&] {
    probes::ProbeSet<2> probes(r.config);
    probes.sample_due(*r.sim);
    for (const auto& s : probes.series()) {
      if (s.name == "water_in_heap") return s.values.at(0);
    }
    ADD_FAILURE() << "no water_in_heap probe";
    return -1.0;
  };
  EXPECT_EQ(probe_reads(), 0.0);

  auto& store = r.sim->particles();
  const auto* x = store.vec(Field::Position);
  auto* phase = store.u8(Field::Phase);
  const auto soil = static_cast<std::uint8_t>(scene::Phase::Soil);
  auto nearest_soil = [&](const sph::Vec<2>& at) {
    std::size_t best = 0;
    double d = 1e9;
    for (std::size_t i = 0; i < store.size(); ++i) {
      if (phase[i] == soil && (x[i] - at).norm() < d) {
        d = (x[i] - at).norm();
        best = i;
      }
    }
    return best;
  };
  const std::size_t deep = nearest_soil({1.0, 0.1});  // the heap is 0.2 m high here, Δx = 0.02 m
  const std::size_t top = nearest_soil({1.0, 0.2});
  ASSERT_GT(x[top][1], 0.17);
  phase[deep] = static_cast<std::uint8_t>(scene::Phase::Water);
  EXPECT_EQ(probe_reads(), 1.0);
  phase[top] = static_cast<std::uint8_t>(scene::Phase::Water);
  EXPECT_EQ(probe_reads(), 1.0);

  // A front end is told once per doubling of the count.
  probes::ProbeSet<2> probes(r.config);
  probes.sample_due(*r.sim);
  std::int64_t next = 1;
  const auto warning = probes::water_in_slide_warning(probes, next);
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("water_in_heap: 1 water particle is more than dx inside the slide at t = 0 s"),
            std::string::npos) << *warning;
  EXPECT_EQ(next, 2);
  EXPECT_FALSE(probes::water_in_slide_warning(probes, next));
  // Under the seepage coupling the slide's pores hold water by design: no warning.
  auto seepage = r.config;
  seepage.plan.seepage = true;
  probes::ProbeSet<2> pore_water(seepage);
  pore_water.sample_due(*r.sim);
  next = 1;
  EXPECT_FALSE(probes::water_in_slide_warning(pore_water, next));

  probes::WaterInSlide<2> counter(r.config.dx, r.config.grid_lo, r.config.grid_hi);
  EXPECT_EQ(counter.count(store, {0.0, 0.0}, {2.0, 1.0}), 1);
  EXPECT_EQ(counter.count(store, {0.0, 0.15}, {2.0, 1.0}), 0);
}

TEST(ThreeD, SmallDamBreakRunsStably) {
  // A 3D build of the same solver: water 0.1 x 0.2 x 0.1 m in a box tank, dx = 0.02 m.
  sim::Config<3> c;
  c.plan.water = true;
  c.dx = 0.02;
  c.h = 1.3 * c.dx;  // in 3D the cubic lattice is least unstable here (bench/lattice_stability.py --dim 3)
  c.gravity = sph::Vec<3>(0, -9.81, 0);
  c.domain_lo = sph::Vec<3>(0, 0, 0);
  c.domain_hi = sph::Vec<3>(0.4, 0.3, 0.1);
  c.grid_lo = c.domain_lo - sph::Vec<3>::Constant(0.2);
  c.grid_hi = c.domain_hi + sph::Vec<3>::Constant(0.2);
  c.water.rho0 = 1000;
  c.water.c0 = 20 * std::sqrt(9.81 * 0.2);
  c.water.mass = 1000 * std::pow(c.dx, 3);
  c.water.alpha = 0.02;
  c.end_time = 0.1;
  c.threads = 2;
  c.speed_limit = 10 * c.water.c0;
  c.probes.push_back({"front", scene::ProbeKind::SurgeFront, {}, {0, 0, 0}, {0.4, 0.05, 0.1}, 0.01});
  sim::InitialParticles<3> ip;
  const int layers = 4;
  for (int i = -layers; i < 20 + layers; ++i) {
    for (int j = -layers; j < 15; ++j) {
      for (int k = -layers; k < 5 + layers; ++k) {
        const sph::Vec<3> x((i + 0.5) * c.dx, (j + 0.5) * c.dx, (k + 0.5) * c.dx);
        const bool inside = i >= 0 && i < 20 && j >= 0 && k >= 0 && k < 5;
        const bool water = inside && i < 5 && j < 10;
        if (inside && !water) continue;
        ip.x.push_back(x);
        ip.v.push_back(sph::Vec<3>::Zero());
        const double p = water ? 1000 * 9.81 * (0.2 - x[1]) : 0.0;
        ip.p.push_back(p);
        ip.rho.push_back(physics::TaitEos(1000, c.water.c0).density(p));
        ip.phase.push_back(static_cast<std::uint8_t>(water ? scene::Phase::Water : scene::Phase::Wall));
        ip.flags.push_back(0);
      }
    }
  }
  sim::Simulation<3> s(c, std::move(ip));
  probes::ProbeSet<3> probes(c);
  run::Observer<3> quiet;
  const auto outcome = run::loop(s, probes, static_cast<io::Writer<3>*>(nullptr), quiet);
  ASSERT_EQ(outcome.status, sim::RunStatus::Completed) << outcome.diagnostic->message();
  const auto& front = probes.series()[0];
  EXPECT_NEAR(front.values.front(), 0.09, 1e-9);
  EXPECT_GT(front.values.back(), 0.13);  // the column has started to collapse
}

}  // namespace
}  // namespace landslide::testing

// The run layer (run/run.hpp) that landslide-solve and the daemon share: its resume from a
// checkpoint lands where a continuous run does, bit for bit; what it cannot start from it
// refuses with the reason its front ends print.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "run/run.hpp"
#include "scenefile/scenario_record.hpp"
#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"
#include "scene_run.hpp"

namespace landslide::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kCoarseDamBreak = {"resolution.dx=0.004", "run.end_time=0.04",
                                                  "run.output_interval=0", "run.checkpoint_interval=0.01"};

// Hears the notes; stops the run once it has passed `stop_at` simulated seconds.
class Recorder final : public run::Listener {
 public:
  explicit Recorder(double stop_at = 1e30) : stop_at_(stop_at) {}
  void on_note(const std::string& note) override { notes.push_back(note); }
  void on_start(const sim::Simulation<2>& sim, const probes::ProbeSet<2>&) override { sim_ = &sim; }
  bool should_stop() override { return sim_ && sim_->time() >= stop_at_; }
  std::vector<std::string> notes;

 private:
  double stop_at_;
  const sim::Simulation<2>* sim_ = nullptr;
};

run::Request request_for(const std::string& scene, const std::vector<std::string>& overrides,
                         const fs::path& result) {
  const auto loaded = scenefile::load_scene_file(source_path(scene), overrides);
  EXPECT_TRUE(loaded.ok());
  run::Request r;
  r.scene = scenefile::to_scene(loaded.scenario);
  r.scenario = scenefile::scenario_record(loaded.scenario);
  r.result_path = result.string();
  r.threads = 2;
  return r;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("landslide_run_layer_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void expect_same_particles(const sim::Simulation<2>& a, const sim::Simulation<2>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  for (const auto& spec : sph::kFieldTable) {
    if (!spec.checkpoint || !a.particles().has(spec.field)) continue;
    const std::size_t bytes = a.size() * sph::ParticleStore<2>::bytes_per_particle(spec);
    EXPECT_EQ(std::memcmp(a.particles().raw(spec.field), b.particles().raw(spec.field), bytes), 0) << spec.name;
  }
}

// A job's run stopped (cancel, drain) and started again finds its own checkpoint, says so, and
// ends where the run that was never stopped ends; its result file is written.
TEST(RunLayer, ResumesFromItsOwnCheckpointIntoTheContinuousRun) {
  const fs::path dir = fresh_dir("own");
  Recorder quiet;
  run::Run continuous(request_for("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, dir / "continuous.h5"),
                      quiet);
  ASSERT_EQ(continuous.advance().status, sim::RunStatus::Completed);

  auto request = request_for("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, dir / "job" / "result.h5");
  request.start = run::Start::OwnCheckpointIfAny;
  {
    Recorder stopper(0.02);
    run::Run first(request, stopper);
    EXPECT_TRUE(stopper.notes.empty()) << "no checkpoint yet: " << stopper.notes.front();
    ASSERT_EQ(first.advance().status, sim::RunStatus::Stopped);
  }
  Recorder again;
  run::Run resumed(request, again);
  ASSERT_EQ(again.notes.size(), 1u);
  EXPECT_EQ(again.notes[0].rfind("resumed from the checkpoint at t = 0.02", 0), 0u) << again.notes[0];
  const auto outcome = resumed.advance();
  ASSERT_EQ(outcome.status, sim::RunStatus::Completed);
  expect_same_particles(continuous.simulation(), resumed.simulation());
  EXPECT_EQ(continuous.probes().series().front().values, resumed.probes().series().front().values);
  resumed.write_result(outcome);
  EXPECT_TRUE(fs::exists(dir / "job" / "result.h5"));
  fs::remove_all(dir);
}

// An unusable checkpoint of its own is told and the run starts from t = 0; one asked for
// (landslide-solve --resume) is refused with the reason.
TEST(RunLayer, AnUnusableCheckpointIsANoteWhenFoundAndARefusalWhenAskedFor) {
  const fs::path dir = fresh_dir("unusable");
  fs::create_directories(dir);
  std::ofstream(dir / "result.h5.checkpoint.h5") << "not a checkpoint";
  auto request = request_for("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, dir / "result.h5");
  request.start = run::Start::OwnCheckpointIfAny;
  Recorder found;
  run::Run afresh(request, found);
  EXPECT_EQ(afresh.simulation().time(), 0.0);
  ASSERT_EQ(found.notes.size(), 1u);
  EXPECT_EQ(found.notes[0].rfind("checkpoint unusable (", 0), 0u) << found.notes[0];

  request.start = run::Start::Checkpoint;
  request.checkpoint = (dir / "result.h5.checkpoint.h5").string();
  Recorder asked;
  try {
    run::Run refused(request, asked);
    ADD_FAILURE() << "resumed from a file that is not a checkpoint";
  } catch (const run::NotStarted& e) {
    EXPECT_EQ(e.why, run::NotStarted::Why::Unresumable) << e.what();
  }
  fs::remove_all(dir);
}

// Asked to resume, a run must have somewhere to go: a checkpoint at its end time is refused.
TEST(RunLayer, RefusesToResumeAtOrPastTheEndTime) {
  const fs::path dir = fresh_dir("past_end");
  Recorder stopper(0.02);
  auto request = request_for("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak, dir / "first.h5");
  {
    run::Run first(request, stopper);
    ASSERT_EQ(first.advance().status, sim::RunStatus::Stopped);
  }
  auto shorter = request_for("scenes/dam_break_martin_moyce.yaml",
                             {"resolution.dx=0.004", "run.end_time=0.01", "run.output_interval=0"}, dir / "on.h5");
  shorter.start = run::Start::Checkpoint;
  shorter.checkpoint = (dir / "first.h5.checkpoint.h5").string();
  Recorder quiet;
  try {
    run::Run refused(shorter, quiet);
    ADD_FAILURE() << "resumed past its end time";
  } catch (const run::NotStarted& e) {
    EXPECT_EQ(e.why, run::NotStarted::Why::Unresumable);
    EXPECT_NE(std::string(e.what()).find("run.end_time (0.01 s) is not after the checkpoint's time"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(RunLayer, AResultDirectoryThatCannotBeMadeIsNamed) {
  // A directory cannot be made under a regular file, not even by root.
  auto request = request_for("scenes/dam_break_martin_moyce.yaml", kCoarseDamBreak,
                             source_path("README.md/out/result.h5"));
  Recorder quiet;
  try {
    run::Run refused(request, quiet);
    ADD_FAILURE() << "a result directory under a file";
  } catch (const run::NotStarted& e) {
    EXPECT_EQ(e.why, run::NotStarted::Why::NoDirectory);
    EXPECT_NE(std::string(e.what()).find("README.md/out"), std::string::npos) << e.what();
    EXPECT_FALSE(e.reason.empty());
  }
}

}  // namespace
}  // namespace landslide::testing

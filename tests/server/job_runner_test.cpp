// The job runner's refusals: what a person reads when a job cannot run or cannot write.
#include "jobs/job_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "scenefile/scene_file.hpp"

namespace landslide::server {
namespace {

class NullSink final : public JobSink {
 public:
  void on_event(const std::string&, v1::JobEvent) override {}
  void on_progress(const std::string&, const v1::JobProgress&) override {}
  void on_gauges(const std::string&, const std::vector<probes::Series>&, bool) override {}
};

// Records warnings and progress events; asks for `stop_on_warning` (if set) at the first warning.
class WarningSink final : public JobSink {
 public:
  explicit WarningSink(RunControl* control = nullptr, StopRequest stop_on_warning = StopRequest::None)
      : control_(control), stop_(stop_on_warning) {}
  void on_event(const std::string&, v1::JobEvent event) override {
    if (event.has_progress()) progress.push_back(event.progress());
    if (!event.has_warning()) return;
    warnings.push_back(event.warning().message());
    if (control_) control_->stop = stop_;
  }
  void on_progress(const std::string&, const v1::JobProgress&) override {}
  void on_gauges(const std::string&, const std::vector<probes::Series>&, bool) override {}
  std::vector<std::string> warnings;
  std::vector<v1::JobProgress> progress;

 private:
  RunControl* control_;
  StopRequest stop_;
};

JobLaunch launch_of(const std::string& scene_path, const std::string& job_dir,
                    const std::vector<std::string>& overrides = {}) {
  const auto loaded = scenefile::load_scene_file(scene_path, overrides);
  EXPECT_TRUE(loaded.ok());
  JobLaunch l;
  l.job_id = "j-0000000000000001";
  loaded.scenario.SerializeToString(&l.scenario);
  l.job_dir = job_dir;
  l.control = std::make_shared<RunControl>();
  return l;
}

TEST(JobRunner, AnUnwritableJobDirectoryFailsTheJobWithThePath) {
  // A directory cannot be made under a regular file, not even by root.
  const auto l = launch_of(std::string(LANDSLIDE_SOURCE_DIR) + "/tests/scenes/solitary_coarse.yaml",
                           std::string(LANDSLIDE_SOURCE_DIR) + "/README.md/jobs/j-0000000000000001");
  NullSink sink;
  const auto out = run_job(l, sink);
  EXPECT_EQ(out.end, RunEnd::Failed);
  EXPECT_NE(out.error.find("cannot create the job directory"), std::string::npos) << out.error;
  EXPECT_NE(out.error.find("README.md/jobs"), std::string::npos) << out.error;
}

TEST(JobRunner, ACorruptRecordFailsTheJobInsteadOfTheDaemon) {
  JobLaunch l = launch_of(std::string(LANDSLIDE_SOURCE_DIR) + "/tests/scenes/solitary_coarse.yaml", "/nonexistent");
  l.scenario = "\xff\xff\xff";
  NullSink sink;
  const auto out = run_job(l, sink);
  EXPECT_EQ(out.end, RunEnd::Failed);
  EXPECT_NE(out.error.find("corrupt job record"), std::string::npos) << out.error;
}

// A slide that settles its initial stress first reports the pre-phase's progress (phase
// SETTLING, then SIMULATING) and says when it is done; a job resumed after a restart takes the settled stress from
// its checkpoint and does not settle again; one whose checkpoint is unusable starts afresh,
// settled.
TEST(JobRunner, ASettlingSlideSettlesOnceAndSaysSo) {
  const auto dir = std::filesystem::temp_directory_path() / ("landslide_settle_job_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  auto l = launch_of(std::string(LANDSLIDE_SOURCE_DIR) + "/tests/scenes/soil_slope.yaml", dir.string(),
                     {"slides[0].drucker_prager.initial_stress=INITIAL_STRESS_SETTLE", "run.end_time=0.01"});
  l.progress_interval = 0.0;  // every report the settling makes
  auto found = [](const std::vector<std::string>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  {
    // A cancel already asked for stops the settling: nothing is written.
    l.control->stop = StopRequest::Cancel;
    WarningSink sink;
    EXPECT_EQ(run_job(l, sink).end, RunEnd::Cancelled);
    EXPECT_TRUE(sink.warnings.empty());
    EXPECT_FALSE(std::filesystem::exists(dir / "result.h5.checkpoint.h5"));
  }
  {
    // Drained as the run starts, after the settling: the stop leaves a checkpoint behind.
    l.control->stop = StopRequest::None;
    WarningSink sink(l.control.get(), StopRequest::Drain);
    EXPECT_EQ(run_job(l, sink).end, RunEnd::Drained);
    ASSERT_EQ(sink.warnings.size(), 1u);
    EXPECT_TRUE(found(sink.warnings, "initial stress settled over")) << sink.warnings[0];
    ASSERT_TRUE(std::filesystem::exists(dir / "result.h5.checkpoint.h5"));
    // The pre-phase's progress comes first, rising to its end, with no simulated time yet.
    const auto first_run = std::find_if(sink.progress.begin(), sink.progress.end(),
                                        [](const v1::JobProgress& p) { return p.phase() != v1::JOB_PHASE_SETTLING; });
    const auto settling = first_run - sink.progress.begin();
    ASSERT_GE(settling, 3) << "settling progress events";
    for (auto p = sink.progress.begin(); p != first_run; ++p) {
      EXPECT_EQ(p->fraction(), 0.0);
      EXPECT_EQ(p->sim_time(), 0.0);
      if (p != sink.progress.begin()) {
        EXPECT_GE(p->settling_fraction(), (p - 1)->settling_fraction());
      }
    }
    EXPECT_EQ(sink.progress[static_cast<std::size_t>(settling - 1)].settling_fraction(), 1.0);
    ASSERT_NE(first_run, sink.progress.end());
    EXPECT_TRUE(std::all_of(first_run, sink.progress.end(),
                            [](const v1::JobProgress& p) { return p.phase() == v1::JOB_PHASE_SIMULATING; }));
  }
  {
    l.control->stop = StopRequest::None;
    WarningSink sink;
    const auto out = run_job(l, sink);
    EXPECT_EQ(out.end, RunEnd::Succeeded) << out.error;
    EXPECT_TRUE(found(sink.warnings, "resumed from the checkpoint"));
    EXPECT_FALSE(found(sink.warnings, "settled"));
    EXPECT_TRUE(std::none_of(sink.progress.begin(), sink.progress.end(),
                             [](const v1::JobProgress& p) { return p.phase() == v1::JOB_PHASE_SETTLING; }));
  }
  {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "result.h5.checkpoint.h5") << "not a checkpoint";
    WarningSink sink;
    const auto out = run_job(l, sink);
    EXPECT_EQ(out.end, RunEnd::Succeeded) << out.error;
    EXPECT_TRUE(found(sink.warnings, "checkpoint unusable"));
    EXPECT_TRUE(found(sink.warnings, "initial stress settled over"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace landslide::server

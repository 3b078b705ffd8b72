#include "jobs/job_runner.hpp"

#include <cerrno>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "jobs/fault_point.hpp"
#include "jobs/sha256.hpp"
#include "run/run.hpp"
#include "scenefile/scenario_record.hpp"
#include "scenefile/translate.hpp"

namespace landslide::server {
namespace {

v1::Summary summary_of(const run::ProbeSet& probes, double threshold) {
  v1::Summary summary;
  for (const auto& s : probes.series()) {
    if (!s.gauge) continue;
    const auto g = run::ProbeSet::summarise(s, threshold);
    auto* out = summary.add_gauges();
    out->set_gauge(s.name);
    out->set_max_crest(g.max_crest);
    out->set_sustained_crest(g.sustained_crest);
    out->set_min_trough(g.min_trough);
    out->set_arrival_time(g.arrival_time);
  }
  return summary;
}

v1::JobProgress progress_of(const sim::Progress& p) {
  v1::JobProgress progress;
  progress.set_phase(p.settling ? v1::JOB_PHASE_SETTLING : v1::JOB_PHASE_SIMULATING);
  if (p.settling) {
    progress.set_settling_fraction(p.fraction);
  } else {
    progress.set_fraction(p.fraction);
    progress.set_sim_time(p.time);
  }
  progress.set_step(p.step);
  progress.set_dt(p.dt);
  progress.set_wall_seconds(p.wall_seconds);
  progress.set_eta_seconds(p.eta_seconds);
  progress.set_particle_steps_per_second(p.particle_steps_per_second);
  return progress;
}

// The job's progress, into its record and onto its event stream.
void publish_progress(const JobLaunch& launch, JobSink& sink, const v1::JobProgress& progress) {
  sink.on_progress(launch.job_id, progress);
  v1::JobEvent event;
  *event.mutable_progress() = progress;
  sink.on_event(launch.job_id, std::move(event));
}

// Feeds the daemon from inside the run; runs on the job's own thread.
class JobObserver final : public run::Listener {
 public:
  JobObserver(const JobLaunch& launch, JobSink& sink) : launch_(launch), sink_(sink) {}

  void on_note(const std::string& note) override { warn(note); }
  void on_start(const run::Simulation& sim, const run::ProbeSet& probes) override {
    sim_ = &sim;
    threshold_ = probes::arrival_threshold(sim.config().dx);
    sink_.on_gauges(launch_.job_id, probes.series(), true);
  }
  void on_progress(const sim::Progress& p) override {
    publish_progress(launch_, sink_, progress_of(p));
    if (p.settling) return;  // the run has not started: no samples yet, no particle lost
    if (++progress_events_ % 5 == 0 && probes_) publish_summary();
    // Told as the count doubles (1, 2, 4, ...), not at every progress event of a splashy run.
    if (sim_->lost_count() >= next_lost_warning_) {
      next_lost_warning_ = 2 * sim_->lost_count();
      warn(std::to_string(sim_->lost_count()) + " water particles have left over the top of the domain (splash)");
    }
  }
  void on_samples(const run::ProbeSet& probes, int) override {
    probes_ = &probes;
    sink_.on_gauges(launch_.job_id, probes.series(), false);
    if (const auto inside = probes::water_in_slide_warning(probes, next_inside_warning_)) warn(*inside);
  }
  bool should_stop() override { return launch_.control->stop.load() != StopRequest::None; }

  void publish_summary() {
    if (!probes_) return;
    v1::JobEvent event;
    *event.mutable_summary() = summary_of(*probes_, threshold_);
    sink_.on_event(launch_.job_id, std::move(event));
  }
  void warn(const std::string& message) {
    v1::JobEvent event;
    event.mutable_warning()->set_message(message);
    sink_.on_event(launch_.job_id, std::move(event));
  }

 private:
  const JobLaunch& launch_;
  JobSink& sink_;
  const run::Simulation* sim_ = nullptr;  // from on_start
  double threshold_ = 0.0;
  const run::ProbeSet* probes_ = nullptr;  // from the first samples
  int progress_events_ = 0;
  std::int64_t next_lost_warning_ = 1;
  std::int64_t next_inside_warning_ = 1;
};

// A failure to write the job's files, said as a person needs it: "disk full" when the file
// system is (nearly) out of space, so an operator knows what to free.
std::string write_failure(const std::string& job_dir, const std::string& what, int saved_errno) {
  std::error_code ec;
  const auto space = std::filesystem::space(job_dir, ec);
  constexpr std::uintmax_t kNearlyFull = 1 << 20;
  if (saved_errno == ENOSPC || (!ec && space.available < kNearlyFull)) {
    return "disk full: the file system of " + job_dir + " has " + std::to_string(ec ? 0 : space.available) +
           " bytes free (" + what + "); its partial files were removed";
  }
  return "cannot write the job's files: " + what + "; its partial files were removed";
}

// The outcome of a job whose run did not start.
JobOutcome not_started(const JobLaunch& launch, const run::NotStarted& e) {
  JobOutcome outcome;
  switch (e.why) {
    case run::NotStarted::Why::Stopped:
      outcome.end = launch.control->stop.load() == StopRequest::Drain ? RunEnd::Drained : RunEnd::Cancelled;
      break;
    case run::NotStarted::Why::NoDirectory:
      outcome.error = "cannot create the job directory '" + launch.job_dir + "': " + e.reason;
      break;
    default:
      outcome.error = e.what();
      break;
  }
  return outcome;
}

}  // namespace

JobOutcome run_job(const JobLaunch& launch, JobSink& sink) {
  JobOutcome outcome;
  v1::Scenario scenario;
  if (!scenario.ParseFromString(launch.scenario)) {
    outcome.error = "the stored scenario cannot be read (corrupt job record)";
    return outcome;
  }
  run::Request request;
  request.scene = scenefile::to_scene(scenario);
  auto& settings = request.scene.run;
  if (!(settings.checkpoint_interval > 0.0)) {
    settings.checkpoint_interval =
        launch.default_checkpoint_interval > 0.0 ? launch.default_checkpoint_interval : settings.end_time / 10.0;
  }
  request.scenario = scenefile::scenario_record(scenario);
  request.result_path = (std::filesystem::path(launch.job_dir) / "result.h5").string();
  request.threads = launch.threads;
  // A job resumed after a restart takes the settled stress from its checkpoint.
  request.start = run::Start::OwnCheckpointIfAny;
  request.progress_interval = launch.progress_interval;
  JobObserver observer(launch, sink);
  try {
    run::Run job(std::move(request), observer);
    const auto ran = job.advance();
    observer.publish_summary();
    if (ran.status == sim::RunStatus::Failed) {
      outcome.error = ran.diagnostic->message();
      return outcome;
    }
    if (ran.status == sim::RunStatus::Stopped && launch.control->stop.load() == StopRequest::Drain) {
      outcome.end = RunEnd::Drained;
      return outcome;
    }
    fault_point("result.before_write");
    job.write_result(ran);
    outcome.result_path = job.result_path();
    outcome.result_sha256 = sha256_file_hex(job.result_path(), outcome.result_bytes);
    outcome.end = ran.status == sim::RunStatus::Completed ? RunEnd::Succeeded : RunEnd::Cancelled;
    fault_point("result.written");
  } catch (const run::NotStarted& e) {
    return not_started(launch, e);
  } catch (const std::exception& e) {
    // HDF5 and file-system failures (disk full, unwritable directory) end this job only. Its
    // files cannot be served (FAILED has no result) and would keep the disk full for the next.
    const int saved_errno = errno;
    outcome = JobOutcome{};
    outcome.error = write_failure(launch.job_dir, e.what(), saved_errno);
    std::error_code ec;
    std::filesystem::remove_all(launch.job_dir, ec);
  }
  return outcome;
}

}  // namespace landslide::server

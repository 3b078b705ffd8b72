#pragma once
// Runs one job attempt on the calling thread through the solver's run layer (run/run.hpp),
// with the job's files under its directory, resuming from the job's checkpoint when one
// exists. Progress, gauge samples and warnings go to a JobSink; a RunControl stops it.
// Executor-agnostic: the local executor calls it on a worker thread; a cluster executor
// would run the same scenario through landslide-solve instead.
#include <atomic>
#include <memory>
#include <string>

#include "landslide/v1/service.pb.h"
#include "probes/probe_set.hpp"

namespace landslide::server {

enum class StopRequest : int { None = 0, Cancel = 1, Drain = 2 };

struct RunControl {
  std::atomic<StopRequest> stop{StopRequest::None};
};

struct JobLaunch {
  std::string job_id;
  int attempt = 1;
  std::string scenario;  // serialized landslide.v1.Scenario
  std::string job_dir;   // result.h5, its checkpoint and snapshots go here
  int threads = 1;
  double progress_interval = 0.5;            // wall s
  double default_checkpoint_interval = 0.0;  // simulated s for scenes without one; 0 = end/10
  std::shared_ptr<RunControl> control;
};

enum class RunEnd { Succeeded, Failed, Cancelled, Drained };

struct JobOutcome {
  RunEnd end = RunEnd::Failed;
  std::string error;  // FAILED: the reason
  std::string result_path;
  std::int64_t result_bytes = 0;
  std::string result_sha256;  // of the file as written, before anything else can touch it
};

class JobSink {
 public:
  virtual ~JobSink() = default;
  // progress, summary or warning events
  virtual void on_event(const std::string& job_id, v1::JobEvent event) = 0;
  virtual void on_progress(const std::string& job_id, const v1::JobProgress& progress) = 0;
  // New samples in `series` (all of them when `reset`: the run started or resumed).
  virtual void on_gauges(const std::string& job_id, const std::vector<probes::Series>& series, bool reset) = 0;
};

JobOutcome run_job(const JobLaunch& launch, JobSink& sink);

}  // namespace landslide::server

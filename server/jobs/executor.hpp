#pragma once
// Executor: where job attempts run. The JobManager decides what runs next; an executor only
// runs it and reports back. The in-process LocalExecutor is the default; a cluster executor
// (e.g. Slurm, handing the scenario to landslide-solve) implements the same interface
// without touching the API layer or the manager.
#include <functional>

#include "jobs/job_runner.hpp"

namespace landslide::server {

class Executor {
 public:
  // Called once per launch, on an executor thread, after the attempt has ended.
  using Done = std::function<void(const JobLaunch&, const JobOutcome&)>;

  virtual ~Executor() = default;
  virtual int capacity() const = 0;  // attempts that can run at once
  // Starts the attempt; the caller guarantees fewer than capacity() are running.
  virtual void start(JobLaunch launch, JobSink& sink, Done done) = 0;
  // Blocks until every started attempt has ended (their controls were told to stop).
  virtual void join() = 0;
};

}  // namespace landslide::server

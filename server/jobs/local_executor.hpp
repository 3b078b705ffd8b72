#pragma once
// LocalExecutor: runs job attempts on a fixed pool of worker threads in this process; each
// attempt's solver uses the launch's OpenMP thread count.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "jobs/executor.hpp"

namespace landslide::server {

class LocalExecutor final : public Executor {
 public:
  explicit LocalExecutor(int workers);
  ~LocalExecutor() override;

  int capacity() const override { return static_cast<int>(threads_.size()); }
  void start(JobLaunch launch, JobSink& sink, Done done) override;
  void join() override;

 private:
  struct Task {
    JobLaunch launch;
    JobSink* sink;
    Done done;
  };
  void work();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Task> tasks_;
  int busy_ = 0;
  bool closing_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace landslide::server

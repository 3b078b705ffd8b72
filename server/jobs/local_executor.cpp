#include "jobs/local_executor.hpp"

namespace landslide::server {

LocalExecutor::LocalExecutor(int workers) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
}

LocalExecutor::~LocalExecutor() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  for (auto& t : threads_) t.join();
}

void LocalExecutor::start(JobLaunch launch, JobSink& sink, Done done) {
  {
    std::lock_guard lock(mutex_);
    tasks_.push_back({std::move(launch), &sink, std::move(done)});
  }
  changed_.notify_all();
}

void LocalExecutor::join() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return tasks_.empty() && busy_ == 0; });
}

void LocalExecutor::work() {
  for (;;) {
    Task task;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !tasks_.empty(); });
      if (tasks_.empty()) return;  // closing
      task = std::move(tasks_.front());
      tasks_.pop_front();
      ++busy_;
    }
    const JobOutcome outcome = run_job(task.launch, *task.sink);
    // `done` may start the next attempt: it queues, and this thread picks it up next.
    task.done(task.launch, outcome);
    {
      std::lock_guard lock(mutex_);
      --busy_;
    }
    changed_.notify_all();
  }
}

}  // namespace landslide::server

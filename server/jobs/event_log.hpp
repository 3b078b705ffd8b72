#pragma once
// EventLog: one attempt's sequence-numbered job events, append-only and shared by every
// watcher. Events are stored once and replayed from any sequence number, so concurrent
// watchers see identical sequences and a reconnecting one misses nothing.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "landslide/v1/service.pb.h"

namespace landslide::server {

enum class LogWait { Ready, Ended, Aborted, Timeout };

class EventLog {
 public:
  EventLog(std::string job_id, int attempt) : job_id_(std::move(job_id)), attempt_(attempt) {}

  int attempt() const { return attempt_; }

  // Stamps the event (seq, attempt, time, job id) and appends it. `terminal` closes the log.
  void append(v1::JobEvent event, bool terminal = false);
  // The seq the next event will get. The store records a terminal event's seq before the
  // event is appended, so a watcher that sees it finds the job's record already final.
  std::int64_t next_seq();
  // The daemon is going away: waiters wake with Aborted.
  void abort();

  // Copies the events with seq > after_seq into `out` (cleared first). Blocks until there is
  // at least one, the log has ended or aborted, or the timeout passes.
  LogWait read_after(std::int64_t after_seq, std::vector<v1::JobEvent>& out, std::chrono::milliseconds timeout);

 private:
  const std::string job_id_;
  const int attempt_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<v1::JobEvent> events_;
  bool ended_ = false, aborted_ = false;
};

}  // namespace landslide::server

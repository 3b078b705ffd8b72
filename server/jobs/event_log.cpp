#include "jobs/event_log.hpp"

#include <google/protobuf/util/time_util.h>

namespace landslide::server {

void EventLog::append(v1::JobEvent event, bool terminal) {
  {
    std::lock_guard lock(mutex_);
    if (ended_) return;  // nothing follows a terminal event
    event.set_seq(static_cast<std::int64_t>(events_.size()) + 1);
    event.set_attempt(attempt_);
    event.set_job_id(job_id_);
    *event.mutable_time() = google::protobuf::util::TimeUtil::GetCurrentTime();
    events_.push_back(std::move(event));
    ended_ = terminal;
  }
  changed_.notify_all();
}

std::int64_t EventLog::next_seq() {
  std::lock_guard lock(mutex_);
  return static_cast<std::int64_t>(events_.size()) + 1;
}

void EventLog::abort() {
  {
    std::lock_guard lock(mutex_);
    aborted_ = true;
  }
  changed_.notify_all();
}

LogWait EventLog::read_after(std::int64_t after_seq, std::vector<v1::JobEvent>& out,
                             std::chrono::milliseconds timeout) {
  out.clear();
  std::unique_lock lock(mutex_);
  const auto first = static_cast<std::size_t>(std::max<std::int64_t>(after_seq, 0));
  const bool woke = changed_.wait_for(lock, timeout, [&] { return events_.size() > first || ended_ || aborted_; });
  for (std::size_t i = first; i < events_.size(); ++i) out.push_back(events_[i]);
  if (!out.empty()) return LogWait::Ready;
  if (ended_) return LogWait::Ended;
  if (aborted_) return LogWait::Aborted;
  return woke ? LogWait::Ready : LogWait::Timeout;
}

}  // namespace landslide::server

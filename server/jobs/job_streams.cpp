// JobManager's streams: WatchJob's events and StreamGauges' samples, live from the job's
// logs while it runs, from the job store and its result file once it has ended.

#include "io/result_reader.hpp"
#include "jobs/job_manager.hpp"
#include "jobs/job_messages.hpp"
#include "scenefile/printable.hpp"

namespace landslide::server {
namespace {

constexpr auto kWakeInterval = std::chrono::milliseconds(200);  // how often a waiting stream checks its client

// Samples per GaugeBatch for `gauges` series on one time axis: at most 1000, and few enough
// that a batch stays near 1 MiB (8 bytes a value), well inside the 4 MiB a standard gRPC
// client accepts by default, however many gauges a job has.
std::int64_t samples_per_batch(std::size_t gauges) {
  constexpr std::int64_t kMaxSamples = 1000;
  constexpr std::int64_t kValuesPerBatch = 128 * 1024;
  return std::clamp<std::int64_t>(kValuesPerBatch / static_cast<std::int64_t>(gauges + 1), 1, kMaxSamples);
}

}  // namespace

std::vector<probes::Series> JobManager::stored_gauges(const JobRecord& r) {
  auto series = planned_gauges(r.scenario);
  if (r.result_path.empty()) return series;
  const std::string path = checked_result(r).path;
  try {
    const io::ResultReader file(path);
    for (auto& s : series) {
      if (!file.has(io::SeriesKind::Gauge, s.name)) continue;
      auto stored = file.series(io::SeriesKind::Gauge, s.name);
      s.t = std::move(stored.t);
      s.values = std::move(stored.values);
    }
  } catch (const io::ResultError& e) {
    throw ApiError(ErrorCode::DataLoss, "job " + r.id + ": its result file " + path + " cannot be read (" +
                                            e.detail() + ")");
  }
  return series;
}

void JobManager::watch(const Caller& caller, const v1::WatchJobRequest& request,
                       const std::function<bool(const v1::JobEvent&)>& write, const Cancelled& cancelled) {
  if (request.after_seq() < 0) throw invalid("after_seq: must not be negative");
  const JobRecord r = visible_job(caller, request.job_id());
  auto log = live_part(r.id, &LiveJob::events);
  if (!log) {
    // Ended before this daemon started: the events are gone, the terminal one is recorded.
    // A watcher that has not seen it (stale attempt, or an earlier seq) gets it; one that has
    // gets the end of the stream.
    v1::JobEvent e = state_event(r.state, r.error.empty() ? "completed" : r.error);
    const std::int64_t seq = std::max<std::int64_t>(r.terminal_seq, 1);
    e.set_seq(seq);
    e.set_attempt(r.attempt);
    e.set_job_id(r.id);
    *e.mutable_time() = stamp(r.finished_us ? r.finished_us : r.created_us);
    if (request.attempt() != r.attempt || request.after_seq() < seq) write(e);
    return;
  }
  std::int64_t after = request.after_seq();
  if (request.attempt() != 0 && request.attempt() != log->attempt()) after = 0;  // stale: replay this attempt
  std::vector<v1::JobEvent> batch;
  for (;;) {
    const LogWait w = log->read_after(after, batch, kWakeInterval);
    for (const auto& e : batch) {
      if (!write(e)) return;
      after = e.seq();
    }
    if (w == LogWait::Ended) return;
    if (w == LogWait::Aborted) {
      throw ApiError(ErrorCode::Unavailable, "the daemon is shutting down; watch again with after_seq = " +
                                                 std::to_string(after) + " once it is back");
    }
    if (w == LogWait::Timeout && cancelled()) return;
  }
}

void JobManager::stream_gauges(const Caller& caller, const v1::StreamGaugesRequest& request,
                               const std::function<bool(const v1::GaugeBatch&)>& write, const Cancelled& cancelled) {
  if (request.after_sample() < 0) throw invalid("after_sample: must not be negative");
  const JobRecord r = visible_job(caller, request.job_id());
  auto log = live_part(r.id, &LiveJob::gauges);
  if (!log) {
    log = std::make_shared<GaugeLog>();
    log->reset(stored_gauges(r));
    log->end();
  }
  const auto names = log->names();
  std::vector<std::size_t> wanted;
  for (int i = 0; i < request.gauges_size(); ++i) {
    const auto it = std::find(names.begin(), names.end(), request.gauges(i));
    if (it == names.end()) {
      std::string have;
      for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
      throw invalid("gauges[" + std::to_string(i) + "]: job " + r.id + " has no gauge " +
                    scenefile::log_field(request.gauges(i), 64) + " (it has: " + (have.empty() ? "none" : have) + ")");
    }
    wanted.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  if (wanted.empty()) {
    for (std::size_t g = 0; g < names.size(); ++g) wanted.push_back(g);
  }
  // Gauges sampled at the same interval share one time axis and travel in one batch.
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t g : wanted) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& grp) { return log->interval(grp.front()) == log->interval(g); });
    if (it == groups.end()) {
      groups.push_back({g});
    } else {
      it->push_back(g);
    }
  }
  std::vector<std::int64_t> next(groups.size(), request.after_sample());
  auto send_available = [&] {
    for (std::size_t k = 0; k < groups.size(); ++k) {
      std::int64_t end = std::numeric_limits<std::int64_t>::max();
      for (std::size_t g : groups[k]) end = std::min(end, log->available(g));
      const std::int64_t batch_samples = samples_per_batch(groups[k].size());
      while (next[k] < end) {
        const std::int64_t last = std::min(end, next[k] + batch_samples);
        v1::GaugeBatch batch;
        batch.set_first_sample(next[k]);
        std::vector<double> t, eta;
        for (std::size_t g : groups[k]) {
          log->copy(g, next[k], last, t, eta);
          auto* series = batch.add_series();
          series->set_gauge(names[g]);
          series->mutable_eta()->Assign(eta.begin(), eta.end());
        }
        batch.mutable_t()->Assign(t.begin(), t.end());
        if (!write(batch)) return false;
        next[k] = last;
      }
    }
    return true;
  };
  for (;;) {
    const bool ended = log->ended();
    if (!send_available()) return;
    if (!request.follow() || ended) return;
    std::vector<std::size_t> all;
    std::vector<std::int64_t> seen;
    for (std::size_t k = 0; k < groups.size(); ++k) {
      for (std::size_t g : groups[k]) {
        all.push_back(g);
        seen.push_back(next[k]);
      }
    }
    const LogWait w = log->wait_beyond(all, seen, kWakeInterval);
    if (w == LogWait::Aborted) {
      throw ApiError(ErrorCode::Unavailable, "the daemon is shutting down; stream again with after_sample once it is back");
    }
    if (w == LogWait::Timeout && cancelled()) return;
  }
}

}  // namespace landslide::server

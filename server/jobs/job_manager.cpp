#include "jobs/job_manager.hpp"

#include <google/protobuf/util/time_util.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "io/hdf5.hpp"
#include "scenefile/translate.hpp"
#include "sim/setup.hpp"

namespace landslide::server {
namespace {

using google::protobuf::util::TimeUtil;
constexpr auto kWakeInterval = std::chrono::milliseconds(200);  // how often a waiting stream checks its client

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string new_job_id() {
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard lock(m);
  char buf[24];
  std::snprintf(buf, sizeof buf, "j-%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

ApiError invalid(const std::string& message) { return {ErrorCode::InvalidArgument, message}; }

void check_request_id(const std::string& id) {
  if (id.size() > 128) throw invalid("request_id: longer than 128 characters");
  for (char c : id) {
    if (c < 0x21 || c > 0x7e) throw invalid("request_id: only printable ASCII without spaces is allowed");
  }
}

void check_labels(const google::protobuf::Map<std::string, std::string>& labels, const char* field) {
  if (labels.size() > 64) throw invalid(std::string(field) + ": more than 64 labels");
  for (const auto& [k, v] : labels) {
    bool ok = !k.empty() && k.size() <= 63;
    for (char c : k) ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-');
    if (!ok) throw invalid(std::string(field) + ": key '" + k + "' must match [a-z0-9_.-]{1,63}");
    if (v.size() > 256) throw invalid(std::string(field) + "[" + k + "]: value longer than 256 bytes");
  }
}

void check_job_id(const std::string& id) {
  if (!is_job_id(id)) throw invalid("job_id: '" + id.substr(0, 40) + "' is not a job id (j- and 16 hex digits)");
}

google::protobuf::Timestamp stamp(std::int64_t us) { return TimeUtil::MicrosecondsToTimestamp(us); }

v1::Job to_job(const JobRecord& r, bool include_scenario) {
  v1::Job job;
  job.set_id(r.id);
  job.set_owner(r.owner);
  job.set_state(static_cast<v1::JobState>(r.state));
  job.set_attempt(r.attempt);
  job.set_priority(r.priority);
  for (const auto& [k, v] : r.labels) (*job.mutable_labels())[k] = v;
  job.set_request_id(r.request_id);
  job.set_name(r.name);
  *job.mutable_created() = stamp(r.created_us);
  if (r.started_us) *job.mutable_started() = stamp(r.started_us);
  if (r.finished_us) *job.mutable_finished() = stamp(r.finished_us);
  if (!r.progress.empty()) job.mutable_progress()->ParseFromString(r.progress);
  job.set_error(r.error);
  if (!r.estimate.empty()) job.mutable_estimate()->ParseFromString(r.estimate);
  job.set_result_bytes(r.result_bytes);
  if (include_scenario) job.mutable_scenario()->ParseFromString(r.scenario);
  return job;
}

v1::JobEvent state_event(JobState state, const std::string& reason) {
  v1::JobEvent e;
  e.mutable_state_change()->set_state(static_cast<v1::JobState>(state));
  e.mutable_state_change()->set_reason(reason);
  return e;
}

// The gauges a job will have, named and timed as its scenario says (before it runs).
std::vector<probes::Series> planned_gauges(const std::string& scenario_bytes) {
  v1::Scenario scenario;
  scenario.ParseFromString(scenario_bytes);
  const auto scene = scenefile::to_scene(scenario);
  std::vector<probes::Series> out;
  for (const auto& g : scene.gauges) {
    probes::Series s;
    s.name = g.name;
    s.gauge = true;
    s.interval = g.sampling_interval > 0 ? g.sampling_interval : scene.run.sample_interval;
    out.push_back(std::move(s));
  }
  return out;
}

// Gauges of a finished job, from its result file (for jobs that ended before this process).
std::vector<probes::Series> stored_gauges(const std::string& scenario_bytes, const std::string& result_path) {
  auto series = planned_gauges(scenario_bytes);
  if (result_path.empty() || !std::filesystem::exists(result_path)) return series;
  auto file = io::open_file_read(result_path);
  for (auto& s : series) {
    const std::string group = "gauges/" + s.name;
    if (!io::exists(file.get(), group)) continue;
    s.t = io::read_f64(file.get(), group + "/t");
    s.values = io::read_f64(file.get(), group + "/eta");
    s.values.resize(s.t.size());
  }
  return series;
}

std::string page_token(const JobRecord& r) { return std::to_string(r.created_us) + "." + r.id; }

std::pair<std::int64_t, std::string> parse_page_token(const std::string& token) {
  const auto dot = token.find('.');
  try {
    if (dot == std::string::npos || !is_job_id(token.substr(dot + 1))) throw std::invalid_argument("shape");
    std::size_t used = 0;
    const std::int64_t created = std::stoll(token.substr(0, dot), &used);
    if (used != dot) throw std::invalid_argument("shape");
    return {created, token.substr(dot + 1)};
  } catch (const std::exception&) {
    throw invalid("page_token: not a token from a previous ListJobs response");
  }
}

}  // namespace

bool is_job_id(const std::string& s) {
  if (s.size() != 18 || s.compare(0, 2, "j-") != 0) return false;
  for (std::size_t i = 2; i < s.size(); ++i) {
    if (!((s[i] >= '0' && s[i] <= '9') || (s[i] >= 'a' && s[i] <= 'f'))) return false;
  }
  return true;
}

JobManager::JobManager(ManagerOptions options, JobStore& store, Executor& executor)
    : options_(std::move(options)), store_(store), executor_(executor) {}

JobManager::~JobManager() { shutdown(); }

std::string JobManager::job_dir(const std::string& job_id) const {
  return (std::filesystem::path(options_.data_dir) / "jobs" / job_id).string();
}

JobManager::LiveJob& JobManager::live_job(const JobRecord& r) {
  LiveJob& live = live_[r.id];
  if (!live.events || live.events->attempt() != r.attempt) live.events = std::make_shared<EventLog>(r.id, r.attempt);
  if (!live.gauges) {
    live.gauges = std::make_shared<GaugeLog>();
    live.gauges->reset(planned_gauges(r.scenario));
  }
  return live;
}

void JobManager::start() {
  std::lock_guard lock(mutex_);
  // A job deleted while running loses its directory when the run stops; a daemon killed in
  // between leaves the directory without a record. Nothing else may live there.
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(options_.data_dir) / "jobs", ec)) {
    const std::string name = entry.path().filename().string();
    if (is_job_id(name) && !store_.get(name)) {
      spdlog::info("event=orphan_removed job={}", name);
      remove_files(name);
    }
  }
  for (const JobRecord& r : store_.recover_interrupted(options_.max_attempts, now_us())) {
    if (r.state == JobState::Failed) {
      spdlog::warn("event=job_failed job={} attempt={} reason=\"{}\"", r.id, r.attempt, r.error);
      continue;
    }
    spdlog::info("event=job_requeued job={} attempt={} interruptions={}", r.id, r.attempt, r.interruptions);
  }
  ListQuery queued;
  queued.states = {JobState::Queued};
  queued.limit = std::numeric_limits<int>::max();
  for (const JobRecord& r : store_.list(queued)) {
    live_job(r).events->append(state_event(
        JobState::Queued, r.started_us ? "requeued after a daemon restart; resumes from its last checkpoint"
                                       : "queued before a daemon restart"));
  }
  dispatch();
}

void JobManager::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (!accepting_) return;
    accepting_ = false;
    for (auto& [id, live] : live_) {
      if (live.control) live.control->stop.store(StopRequest::Drain);
    }
  }
  executor_.join();  // every running attempt has checkpointed and been requeued
  std::lock_guard lock(mutex_);
  for (auto& [id, live] : live_) {
    if (live.events) live.events->abort();
    if (live.gauges) live.gauges->abort();
  }
  spdlog::info("event=jobs_drained");
}

v1::Job JobManager::submit(const Caller& caller, const v1::SubmitJobRequest& request) {
  check_request_id(request.request_id());
  if (request.priority() < -100 || request.priority() > 100) throw invalid("priority: must be within [-100, 100]");
  check_labels(request.labels(), "labels");

  // A retry of an accepted submit gets its job back, even when quotas are now full.
  if (!request.request_id().empty()) {
    if (auto existing = store_.find_request(caller.user, request.request_id())) return to_job(*existing, false);
  }

  const auto report = scenefile::validate_scenario(request.scenario(), options_.limits);
  if (!report.valid()) {
    std::string message;
    for (const auto& issue : report.issues()) {
      if (issue.severity() != v1::SEVERITY_ERROR) continue;
      message += (message.empty() ? "" : "; ") + issue.field_path() + ": " + issue.message();
    }
    const bool too_big = report.estimate().total_particles() > options_.limits.max_particles;
    ApiError error(too_big ? ErrorCode::ResourceExhausted : ErrorCode::InvalidArgument, "scenario: " + message);
    error.report = report;
    throw error;
  }
  if (auto why = sim::unsupported(scenefile::to_scene(request.scenario()))) throw invalid("scenario." + *why);

  JobRecord r;
  r.owner = caller.user;
  r.request_id = request.request_id();
  r.name = request.scenario().name();
  r.priority = request.priority();
  for (const auto& [k, v] : request.labels()) r.labels[k] = v;
  request.scenario().SerializeToString(&r.scenario);
  report.estimate().SerializeToString(&r.estimate);

  std::lock_guard lock(mutex_);
  if (!accepting_) throw ApiError(ErrorCode::Unavailable, "the daemon is shutting down; submit again later");
  const int active = store_.active_count(caller.user);
  if (active >= options_.max_active_jobs_per_user) {
    throw ApiError(ErrorCode::ResourceExhausted,
                   "user " + caller.user + " has " + std::to_string(active) +
                       " jobs queued or running (limits.max_active_jobs_per_user = " +
                       std::to_string(options_.max_active_jobs_per_user) + ")");
  }
  if (options_.result_quota_bytes > 0) {
    const auto used = store_.result_bytes_total(caller.user);
    if (used >= options_.result_quota_bytes) {
      throw ApiError(ErrorCode::ResourceExhausted, "user " + caller.user + " uses " + std::to_string(used) +
                                                       " bytes of results (limits.result_quota_bytes = " +
                                                       std::to_string(options_.result_quota_bytes) +
                                                       "); delete old jobs first");
    }
  }
  r.id = new_job_id();
  r.created_us = now_us();
  auto [stored, inserted] = store_.insert(r);
  if (!inserted) return to_job(stored, false);  // a concurrent retry with the same request_id won
  live_job(stored).events->append(state_event(JobState::Queued, "submitted by " + caller.user));
  spdlog::info("event=job_submitted job={} owner={} name=\"{}\" particles={} priority={}", stored.id, stored.owner,
               stored.name, report.estimate().total_particles(), stored.priority);
  dispatch();
  return to_job(*store_.get(stored.id), false);
}

void JobManager::dispatch() {
  while (accepting_ && running_ < executor_.capacity()) {
    auto next = store_.next_queued();
    if (!next) return;
    if (!store_.mark_running(next->id, now_us())) return;
    LiveJob& live = live_job(*next);
    live.control = std::make_shared<RunControl>();
    live.events->append(state_event(JobState::Running, "running on " + std::to_string(options_.threads_per_job) +
                                                           " threads, attempt " + std::to_string(next->attempt)));
    ++running_;
    JobLaunch launch;
    launch.job_id = next->id;
    launch.attempt = next->attempt;
    launch.scenario = next->scenario;
    launch.job_dir = job_dir(next->id);
    launch.threads = options_.threads_per_job;
    launch.progress_interval = options_.progress_interval;
    launch.default_checkpoint_interval = options_.default_checkpoint_interval;
    launch.control = live.control;
    spdlog::info("event=job_started job={} attempt={}", next->id, next->attempt);
    executor_.start(std::move(launch), *this,
                    [this](const JobLaunch& l, const JobOutcome& o) { attempt_done(l, o); });
  }
}

void JobManager::attempt_done(const JobLaunch& launch, const JobOutcome& outcome) {
  std::lock_guard lock(mutex_);
  --running_;
  LiveJob& live = live_[launch.job_id];
  live.control.reset();
  const std::int64_t now = now_us();
  switch (outcome.end) {
    case RunEnd::Succeeded: {
      // The record is final before the terminal event is visible: a watcher that reads it
      // and asks GetJob must see SUCCEEDED. (The attempt's thread is done: no event can come
      // between next_seq and append.)
      store_.finish(launch.job_id, JobState::Succeeded, "", outcome.result_path, outcome.result_bytes,
                    live.events->next_seq(), now);
      live.events->append(state_event(JobState::Succeeded, "completed"), true);
      spdlog::info("event=job_succeeded job={} result_bytes={}", launch.job_id, outcome.result_bytes);
      break;
    }
    case RunEnd::Cancelled: {
      const std::string reason = "cancelled by " + live.cancelled_by;
      store_.finish(launch.job_id, JobState::Cancelled, reason, outcome.result_path, outcome.result_bytes,
                    live.events->next_seq(), now);
      live.events->append(state_event(JobState::Cancelled, reason), true);
      spdlog::info("event=job_cancelled job={} by={}", launch.job_id, live.cancelled_by);
      break;
    }
    case RunEnd::Failed: {
      store_.finish(launch.job_id, JobState::Failed, outcome.error, "", 0, live.events->next_seq(), now);
      live.events->append(state_event(JobState::Failed, outcome.error), true);
      spdlog::warn("event=job_failed job={} attempt={} reason=\"{}\"", launch.job_id, launch.attempt, outcome.error);
      break;
    }
    case RunEnd::Drained:
      store_.requeue_drained(launch.job_id);
      spdlog::info("event=job_drained job={} attempt={}", launch.job_id, launch.attempt);
      break;
  }
  if (outcome.end != RunEnd::Drained) live.gauges->end();
  if (live.deleted) {
    remove_files(launch.job_id);
    live_.erase(launch.job_id);
  }
  dispatch();
}

JobRecord JobManager::visible_job(const Caller& caller, const std::string& job_id) {
  check_job_id(job_id);
  auto r = store_.get(job_id);
  // Another user's job answers exactly like a missing one: existence does not leak.
  if (!r || (r->owner != caller.user && !caller.admin)) throw ApiError(ErrorCode::NotFound, "job " + job_id + " not found");
  return *r;
}

v1::Job JobManager::get(const Caller& caller, const std::string& job_id, bool include_scenario) {
  return to_job(visible_job(caller, job_id), include_scenario);
}

v1::ListJobsResponse JobManager::list(const Caller& caller, const v1::ListJobsRequest& request) {
  if (request.page_size() < 0) throw invalid("page_size: must not be negative");
  ListQuery q;
  if (!caller.admin) q.owner = caller.user;
  q.limit = request.page_size() == 0 ? 50 : std::min(request.page_size(), 500);
  for (int i = 0; i < request.states_size(); ++i) {
    const int s = request.states(i);
    if (s < 1 || s > 5) throw invalid("states[" + std::to_string(i) + "]: not a job state");
    q.states.push_back(static_cast<JobState>(s));
  }
  check_labels(request.labels(), "labels");
  for (const auto& [k, v] : request.labels()) q.labels[k] = v;
  if (!request.page_token().empty()) q.before = parse_page_token(request.page_token());
  const int page = q.limit;
  q.limit = page + 1;  // one more tells whether another page follows
  auto rows = store_.list(q);
  v1::ListJobsResponse out;
  for (int i = 0; i < static_cast<int>(rows.size()) && i < page; ++i) *out.add_jobs() = to_job(rows[i], false);
  if (static_cast<int>(rows.size()) > page) out.set_next_page_token(page_token(rows[page - 1]));
  return out;
}

v1::Job JobManager::cancel(const Caller& caller, const std::string& job_id) {
  const JobRecord r = visible_job(caller, job_id);
  std::lock_guard lock(mutex_);
  const auto now = store_.get(job_id);
  if (!now) throw ApiError(ErrorCode::NotFound, "job " + job_id + " not found");
  if (is_terminal(now->state)) {
    throw ApiError(ErrorCode::FailedPrecondition,
                   "job " + job_id + " has already ended (" + state_name(now->state) + ")");
  }
  LiveJob& live = live_job(*now);
  if (live.control) {
    // Running: the attempt stops at its next step, writes what it has, then ends CANCELLED.
    live.cancelled_by = caller.user;
    live.control->stop.store(StopRequest::Cancel);
  } else {
    const std::string reason = "cancelled by " + caller.user + " while queued";
    store_.finish(job_id, JobState::Cancelled, reason, "", 0, live.events->next_seq(), now_us());
    live.events->append(state_event(JobState::Cancelled, reason), true);
    live.gauges->end();
  }
  spdlog::info("event=job_cancel job={} by={}", job_id, caller.user);
  return to_job(*store_.get(job_id), false);
}

void JobManager::remove(const Caller& caller, const std::string& job_id) {
  visible_job(caller, job_id);
  std::lock_guard lock(mutex_);
  auto it = live_.find(job_id);
  const bool running = it != live_.end() && it->second.control;
  if (running) {
    it->second.deleted = true;
    it->second.cancelled_by = caller.user + " (deleted)";
    it->second.control->stop.store(StopRequest::Cancel);
  } else {
    if (it != live_.end()) {
      it->second.events->append(state_event(JobState::Cancelled, "deleted by " + caller.user), true);
      it->second.gauges->end();
      live_.erase(it);
    }
    remove_files(job_id);
  }
  store_.remove(job_id);
  spdlog::info("event=job_deleted job={} by={} running={}", job_id, caller.user, running);
}

void JobManager::remove_files(const std::string& job_id) const {
  std::error_code ec;
  std::filesystem::remove_all(job_dir(job_id), ec);
  if (ec) spdlog::warn("event=job_files_not_removed job={} reason=\"{}\"", job_id, ec.message());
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
    log->reset(stored_gauges(r.scenario, r.result_path));
    log->end();
  }
  const auto names = log->names();
  std::vector<std::size_t> wanted;
  for (int i = 0; i < request.gauges_size(); ++i) {
    const auto it = std::find(names.begin(), names.end(), request.gauges(i));
    if (it == names.end()) {
      std::string have;
      for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
      throw invalid("gauges[" + std::to_string(i) + "]: job " + r.id + " has no gauge '" + request.gauges(i) +
                    "' (it has: " + (have.empty() ? "none" : have) + ")");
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
  constexpr std::int64_t kBatch = 1000;
  auto send_available = [&] {
    for (std::size_t k = 0; k < groups.size(); ++k) {
      std::int64_t end = std::numeric_limits<std::int64_t>::max();
      for (std::size_t g : groups[k]) end = std::min(end, log->available(g));
      while (next[k] < end) {
        const std::int64_t last = std::min(end, next[k] + kBatch);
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

std::string JobManager::result_path(const Caller& caller, const std::string& job_id) {
  const JobRecord r = visible_job(caller, job_id);
  const bool has_result =
      (r.state == JobState::Succeeded || r.state == JobState::Cancelled) && !r.result_path.empty();
  if (!has_result) {
    throw ApiError(ErrorCode::FailedPrecondition, "job " + job_id + " is " + state_name(r.state) +
                                                      "; its result exists once it has SUCCEEDED");
  }
  if (!std::filesystem::exists(r.result_path)) {
    throw ApiError(ErrorCode::FailedPrecondition, "job " + job_id + ": its result file is gone from the data directory");
  }
  return r.result_path;
}

void JobManager::on_event(const std::string& job_id, v1::JobEvent event) {
  auto log = live_part(job_id, &LiveJob::events);
  if (log) log->append(std::move(event));
}

void JobManager::on_progress(const std::string& job_id, const v1::JobProgress& progress) {
  store_.update_progress(job_id, progress.SerializeAsString());
}

void JobManager::on_gauges(const std::string& job_id, const std::vector<probes::Series>& series, bool reset) {
  auto log = live_part(job_id, &LiveJob::gauges);
  if (!log) return;
  if (reset) {
    log->reset(series);
  } else {
    log->extend(series);
  }
}

}  // namespace landslide::server

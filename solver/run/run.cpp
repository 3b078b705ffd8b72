#include "run/run.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "sim/initial_settling.hpp"
#include "sim/setup.hpp"

#ifndef LANDSLIDE_VERSION
#error "LANDSLIDE_VERSION must be defined by the build"
#endif

namespace landslide::run {
namespace {

void create_directory_of(const std::string& result_path) {
  const auto dir = std::filesystem::path(result_path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw NotStarted(NotStarted::Why::NoDirectory,
                     "cannot create the directory '" + dir.string() + "': " + ec.message(), ec.message());
  }
}

}  // namespace

io::RunMetadata run_metadata(const io::ScenarioRecord& scenario, const scene::Scene& scene,
                             const sim::Config<kDim>& config) {
  io::RunMetadata meta;
  meta.scenario = scenario;
  meta.solver_version = LANDSLIDE_VERSION;
  meta.physics = config.plan.describe();
  if (std::any_of(scene.slides.begin(), scene.slides.end(), scene::settles_initial_stress)) {
    meta.physics.emplace_back("soil: initial stress by damped gravity loading before t = 0 (SETTLE)");
  }
  meta.kernel = scene.numerics.kernel == scene::Kernel::WendlandC2 ? "wendland_c2" : "cubic_spline";
  meta.integrator = "kick_drift_kick";
  return meta;
}

Run::Run(Request request, Listener& listener) : request_(std::move(request)), listener_(listener) {
  const bool resuming =
      request_.start == Start::Checkpoint ||
      (request_.start == Start::OwnCheckpointIfAny &&
       std::filesystem::exists(io::RunFiles<kDim>::checkpoint_path_for(request_.result_path)));
  set_up(!resuming);  // a resumed run takes the settled stress from its checkpoint
  create_directory_of(request_.result_path);
  files_ = std::make_unique<io::RunFiles<kDim>>(request_.result_path,
                                                run_metadata(request_.scenario, request_.scene, sim_->config()));
  const auto resumed = resuming ? resume() : std::nullopt;
  if (const auto& settled = sim_->config().settled) listener_.on_note(sim::settling_message(*settled));
  if (resumed) listener_.on_note(*resumed);
  listener_.on_start(*sim_, *probes_);
}

void Run::set_up(bool settle) {
  sim::SettlingWatch watch;
  watch.should_stop = [this] { return listener_.should_stop(); };
  watch.progress = [this](const sim::Progress& p) { listener_.on_progress(p); };
  watch.interval = request_.progress_interval;
  static_assert(kDim == 2, "sim::setup_2d sets up plane scenes only");
  sim::Setup2 setup;
  try {
    setup = sim::setup_2d(request_.scene, request_.threads.value_or(0), settle, watch);
  } catch (const sim::SetupStopped& e) {
    throw NotStarted(NotStarted::Why::Stopped, e.what());
  } catch (const std::invalid_argument& e) {
    throw NotStarted(NotStarted::Why::Unrunnable, e.what());
  }
  if (request_.threads) setup.config.threads = *request_.threads;
  sim_ = std::make_unique<Simulation>(setup.config, std::move(setup.particles));
  probes_ = std::make_unique<ProbeSet>(setup.config);
}

std::optional<std::string> Run::resume() {
  const bool asked = request_.start == Start::Checkpoint;
  try {
    io::restore_checkpoint(asked ? request_.checkpoint : files_->checkpoint_path(), files_->metadata(), *sim_,
                           *probes_);
  } catch (const std::exception& e) {
    if (asked) throw NotStarted(NotStarted::Why::Unresumable, e.what());
    const std::string note = std::string("checkpoint unusable (") + e.what() + "); starting from t = 0";
    set_up(true);  // settled this time, if a slide asks
    return note;
  }
  const double end = sim_->config().end_time;
  // Asked for, a resume is to run on; found after a restart, a checkpoint may have been taken
  // at the very end, and the run then only writes its result.
  if (asked && sim_->time() >= end) {
    std::ostringstream why;
    why << "run.end_time (" << end << " s) is not after the checkpoint's time (" << sim_->time() << " s)";
    throw NotStarted(NotStarted::Why::Unresumable, why.str());
  }
  if (asked) return std::nullopt;  // the user asked for it: nothing to tell
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", sim_->time());
  return std::string("resumed from the checkpoint at t = ") + t + " s";
}

sim::RunOutcome Run::advance() {
  LoopOptions options;
  options.progress_interval = request_.progress_interval;
  return loop(*sim_, *probes_, files_.get(), listener_, options);
}

double Run::arrival_threshold() const { return probes::arrival_threshold(sim_->config().dx); }

void Run::write_result(const sim::RunOutcome& outcome) const {
  files_->write_result(*sim_, *probes_, outcome, arrival_threshold());
}

}  // namespace landslide::run

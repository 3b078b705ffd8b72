// landslide-solve: the stand-alone solver front end.
//
//   landslide-solve --validate SCENE.yaml [--json] [--set FIELD=VALUE]... [--max-particles N]
//   landslide-solve SCENE.yaml --out RESULT.h5 [--threads N] [--set FIELD=VALUE]...
//                   [--summary-json FILE] [--resume CHECKPOINT] [--quiet]
//
// Exit status: 0 valid / completed, 1 the run failed (the guard stopped it), 2 invalid scene
// or unusable input, 64 usage error, 130 stopped by a signal (checkpoint written; nothing while
// the initial stress settles).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "run/run.hpp"
#include "run_report.hpp"
#include "scenefile/report_text.hpp"
#include "scenefile/scenario_record.hpp"
#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

class TerminalObserver final : public landslide::run::Listener {
 public:
  explicit TerminalObserver(bool bar) : bar_(bar) {}
  // The run's progress, and the settling pre-phase's before it (its line ends when it is done).
  void on_progress(const landslide::sim::Progress& p) override {
    if (!bar_) return;
    const int width = 30;
    const int filled = static_cast<int>(p.fraction * width);
    std::fprintf(stderr, "\r%s[%-*s] %5.1f%%  t = %.4f / %.4g s  step %lld  dt %.2e s  %.2f M particle-steps/s  ETA %.0f s ",
                 p.settling ? "settling " : "", width, std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 100.0 * p.fraction, p.time, p.end_time, static_cast<long long>(p.step), p.dt,
                 p.particle_steps_per_second / 1e6, p.eta_seconds);
    if (p.settling && p.fraction >= 1.0) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
  void on_samples(const landslide::run::ProbeSet& probes, int) override {
    if (const auto inside = landslide::probes::water_in_slide_warning(probes, next_inside_warning_)) {
      std::fprintf(stderr, "%slandslide-solve: warning: %s\n", bar_ ? "\n" : "", inside->c_str());
    }
  }
  void on_note(const std::string& note) override { std::fprintf(stderr, "landslide-solve: %s\n", note.c_str()); }
  bool should_stop() override { return g_stop.load(); }
  void finish() const {
    if (bar_) std::fprintf(stderr, "\n");
  }

 private:
  bool bar_;
  std::int64_t next_inside_warning_ = 1;
};

int validate_only(const std::string& scene_path, const std::vector<std::string>& overrides, bool json,
                  const landslide::scene::Limits& limits) {
  const auto loaded = landslide::scenefile::load_scene_file(scene_path, overrides);
  const auto report = loaded.ok() ? landslide::scenefile::validate_scenario(loaded.scenario, limits)
                                  : landslide::scenefile::report_from_parse_issues(loaded.issues);
  if (json) {
    std::cout << landslide::scenefile::report_to_json(report) << "\n";
  } else {
    std::cout << landslide::scenefile::format_report(report, scene_path, loaded.scenario.name());
  }
  return report.valid() ? 0 : 2;
}

struct RunArgs {
  std::string scene_path, out_path, summary_path, resume_path;
  std::vector<std::string> overrides;
  landslide::scene::Limits limits;
  int threads = 0;
  bool quiet = false;
};

// The exit status and message of a run that did not start.
int not_started(const landslide::run::NotStarted& e, const std::string& scene_path) {
  using Why = landslide::run::NotStarted::Why;
  switch (e.why) {
    case Why::Stopped:
      std::cerr << "\nlandslide-solve: " << e.what() << "; nothing written\n";
      return 130;
    case Why::Unrunnable:
      std::cerr << "landslide-solve: " << scene_path << ": " << e.what() << "\n";
      return 2;
    case Why::Unresumable:
      std::cerr << "landslide-solve: cannot resume: " << e.what() << "\n";
      return 2;
    case Why::NoDirectory:
      break;
  }
  std::cerr << "landslide-solve: " << e.what() << "\n";
  return 2;
}

int run_scene(const RunArgs& args) {
  const auto loaded = landslide::scenefile::load_scene_file(args.scene_path, args.overrides);
  const auto report = loaded.ok() ? landslide::scenefile::validate_scenario(loaded.scenario, args.limits)
                                  : landslide::scenefile::report_from_parse_issues(loaded.issues);
  if (!report.valid()) {
    std::cerr << landslide::scenefile::format_report(report, args.scene_path, loaded.scenario.name());
    return 2;
  }
  landslide::run::Request request;
  request.scene = landslide::scenefile::to_scene(loaded.scenario);
  request.scenario = landslide::scenefile::scenario_record(loaded.scenario);
  request.result_path = args.out_path;
  if (args.threads > 0) request.threads = args.threads;
  if (!args.resume_path.empty()) {
    request.start = landslide::run::Start::Checkpoint;
    request.checkpoint = args.resume_path;
  }
  for (std::size_t i = 0; i < request.scene.slides.size() && args.resume_path.empty(); ++i) {
    if (landslide::scene::settles_initial_stress(request.scene.slides[i])) {
      std::cerr << "landslide-solve: settling the initial stress of slides[" << i << "] before the run\n";
    }
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  TerminalObserver observer(!args.quiet && isatty(STDERR_FILENO));
  std::optional<landslide::run::Run> run;
  try {
    run.emplace(std::move(request), observer);
  } catch (const landslide::run::NotStarted& e) {
    return not_started(e, args.scene_path);
  }
  landslide::sim::RunOutcome outcome;
  try {
    outcome = run->advance();
  } catch (const std::exception& e) {
    observer.finish();
    std::cerr << "landslide-solve: " << e.what() << "\n";
    return 1;
  }
  observer.finish();
  if (outcome.status == landslide::sim::RunStatus::Failed) {
    std::cerr << "landslide-solve: run failed: " << outcome.diagnostic->message() << "\n";
    return 1;
  }
  run->write_result(outcome);
  const double threshold = run->arrival_threshold();
  const std::string summary =
      landslide::app::summary_json(run->simulation(), run->probes(), outcome, threshold, args.out_path);
  if (!args.summary_path.empty()) {
    std::ofstream(args.summary_path) << summary << "\n";
  }
  std::cout << landslide::app::summary_text(run->simulation(), run->probes(), outcome, threshold, args.out_path);
  return outcome.status == landslide::sim::RunStatus::Stopped ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"landslide-solve: validate and run a landslide-wave scene"};
  RunArgs args;
  bool validate = false, json = false;
  app.add_option("scene", args.scene_path, "scene file (YAML)")->required();
  app.add_flag("--validate", validate, "check the scene and print the report with the cost estimate");
  app.add_flag("--json", json, "with --validate: print the report as JSON (landslide.v1.ValidationReport)");
  app.add_option("--set", args.overrides, "override a field first, e.g. resolution.dx=0.005")->type_name("FIELD=VALUE");
  app.add_option("--max-particles", args.limits.max_particles, "particle limit")->capture_default_str();
  app.add_option("--out", args.out_path, "result file (HDF5) to write");
  app.add_option("--threads", args.threads, "worker threads (default: the scene's, else all cores)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--summary-json", args.summary_path, "write the run summary as JSON to this file");
  app.add_option("--resume", args.resume_path,
                 "continue from this checkpoint (RESULT.h5.checkpoint.h5); the scene may differ from its own in "
                 "run.end_time, output_interval, checkpoint_interval and threads only");
  app.add_flag("-q,--quiet", args.quiet, "no progress bar");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 64;
  }
  if (validate) return validate_only(args.scene_path, args.overrides, json, args.limits);
  if (args.out_path.empty()) {
    std::cerr << "landslide-solve: give --out RESULT.h5 to run, or --validate to check the scene\n";
    return 64;
  }
  return run_scene(args);
}

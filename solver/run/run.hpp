#pragma once
// One run of a scene, the same for landslide-solve and the daemon's job runner: the scene
// set up (the initial stress of a slide settled unless the run resumes), the simulation, its
// probes and its files, a resume from a checkpoint, the run loop and the result file. The
// front ends keep only what is theirs: how they show progress and notes, how they stop a
// run, and what an error means to their user.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "io/run_files.hpp"
#include "run/dimension.hpp"
#include "run/loop.hpp"
#include "scene/scene.hpp"

namespace landslide::run {

// What a front end hears from a run: the loop's reports (the settling's progress among them,
// with `settling` set) and, before the loop, what the run starts from.
class Listener : public Observer<kDim> {
 public:
  // A line for the user before the run: the settled initial stress, a resume.
  virtual void on_note(const std::string&) {}
  // The run is about to start from this state (t = 0, or the checkpoint's time).
  virtual void on_start(const Simulation&, const ProbeSet&) {}
};

enum class Start {
  Fresh,       // from t = 0
  Checkpoint,  // from Request::checkpoint (landslide-solve --resume); one that cannot be used is an error
  OwnCheckpointIfAny,  // from the result's own checkpoint when there is one (a job after a
                       // restart); one that cannot be used is told as a note, and the run starts afresh
};

struct Request {
  scene::Scene scene;              // valid
  io::ScenarioRecord scenario;     // the scenario as submitted, for the files
  std::string result_path;         // RESULT.h5; its directory is created
  std::optional<int> threads;      // set: the run's thread count (0: every core); unset: the scene's
  Start start = Start::Fresh;
  std::string checkpoint;          // Start::Checkpoint: the file
  double progress_interval = 0.5;  // s of wall time between progress reports
};

// Why a run did not start; what() says it for a person.
class NotStarted : public std::runtime_error {
 public:
  enum class Why {
    Stopped,      // should_stop() while a slide's initial stress settled; nothing written
    Unrunnable,   // the scene asks for what this solver cannot run (std::invalid_argument of setup)
    Unresumable,  // Start::Checkpoint: another scenario's checkpoint, or one at or past run.end_time
    NoDirectory,  // the result's directory cannot be created; `reason` is the system's
  };
  NotStarted(Why w, const std::string& what, std::string system_reason = {})
      : std::runtime_error(what), why(w), reason(system_reason.empty() ? what : std::move(system_reason)) {}
  Why why;
  std::string reason;
};

class Run {
 public:
  // Sets up, opens the files and resumes as `request.start` says, then tells `listener` its
  // notes and the state it starts from. Throws NotStarted; HDF5 and file-system failures
  // throw std::runtime_error.
  Run(Request request, Listener& listener);

  // The run loop, to run.end_time or until the listener stops it.
  sim::RunOutcome advance();
  // Writes RESULT.h5 (after a completed or stopped run).
  void write_result(const sim::RunOutcome& outcome) const;

  const Simulation& simulation() const { return *sim_; }
  const ProbeSet& probes() const { return *probes_; }
  const std::string& result_path() const { return files_->result_path(); }
  // |η| a gauge must exceed for the wave to have arrived (probes::arrival_threshold).
  double arrival_threshold() const;

 private:
  void set_up(bool settle);
  // Restores the checkpoint that `request_.start` names; returns the note it makes, if any.
  std::optional<std::string> resume();

  Request request_;
  Listener& listener_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<ProbeSet> probes_;
  std::unique_ptr<io::RunFiles<kDim>> files_;
};

// The metadata the files of a run record: the scenario, and the solver's version, active
// physics, kernel and integrator for `config`.
io::RunMetadata run_metadata(const io::ScenarioRecord& scenario, const scene::Scene& scene,
                             const sim::Config<kDim>& config);

}  // namespace landslide::run

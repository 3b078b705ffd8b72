#pragma once
// The files of a run, all HDF5 (layout in docs/API.md "Result file"):
//   RESULT.h5                    metadata attributes, /gauges/<name>/{t,eta}, /probes/<name>/{t,value},
//                                /snapshots/<k> (external links into the snapshot files)
//   RESULT.snapshots/snap_<k>.h5 one self-contained file per snapshot (/particles/...)
//   RESULT.xdmf                  XDMF 3 temporal collection over the snapshots, for ParaView
//   RESULT.checkpoint.h5         the latest full integrator state (replaced atomically)
// The result file is written last, through a temporary name, so a half-written result never
// appears under RESULT.h5.
#include <string>
#include <vector>

#include "io/writer.hpp"
#include "probes/probe_set.hpp"
#include "sim/run_outcome.hpp"

namespace landslide::io {

// The scenario as the files of its run record it.
struct ScenarioRecord {
  std::string json;  // as submitted (protobuf JSON)
  // The scenario less what a resumed run may change: run.end_time, output_interval,
  // checkpoint_interval and threads. A checkpoint resumes under a scenario that differs from
  // its own only there: to run on past the end, or to take snapshots more often from the
  // checkpoint while tracing a failure. Empty: only the same scenario resumes.
  std::string resume_json;
  std::string name;
};

struct RunMetadata {
  ScenarioRecord scenario;
  std::string solver_version;
  std::vector<std::string> physics;  // the active terms (PhysicsPlan::describe)
  std::string kernel, integrator;
};

template <int D>
class RunFiles final : public Writer<D> {
 public:
  RunFiles(std::string result_path, RunMetadata meta);

  const std::string& result_path() const { return result_; }
  const RunMetadata& metadata() const { return meta_; }
  std::string checkpoint_path() const { return checkpoint_path_for(result_); }
  // Where the checkpoint of a run writing `result_path` lives (whether one is there to resume).
  static std::string checkpoint_path_for(const std::string& result_path) { return result_path + ".checkpoint.h5"; }

  void snapshot(const sim::Simulation<D>& sim, int index) override;
  void checkpoint(const sim::Simulation<D>& sim, const probes::ProbeSet<D>& probes) override;

  // Writes RESULT.h5 (after a completed or stopped run).
  void write_result(const sim::Simulation<D>& sim, const probes::ProbeSet<D>& probes, const sim::RunOutcome& outcome,
                    double gauge_threshold) const;

 private:
  void write_xdmf() const;

  std::string result_;
  std::string snapshot_dir_;
  RunMetadata meta_;
  struct SnapshotInfo {
    int index;
    double time;
    std::size_t particles;
    std::string file;  // relative to the result's directory
    bool soil = false;  // holds the soil group's fields
  };
  std::vector<SnapshotInfo> snapshots_;
};

// Restores a simulation and its probes from a checkpoint written for the same scenario, or for
// one that differs only in what ScenarioRecord::resume_json leaves out. Throws std::runtime_error
// when the file does not match (other scenario, other size).
template <int D>
void restore_checkpoint(const std::string& path, const RunMetadata& meta, sim::Simulation<D>& sim,
                        probes::ProbeSet<D>& probes);

extern template class RunFiles<2>;
extern template class RunFiles<3>;

}  // namespace landslide::io

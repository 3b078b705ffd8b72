#pragma once
// Where a run's periodic output goes: the run loop (run/loop.hpp) hands each due snapshot
// and checkpoint to a Writer; the HDF5 run files (run_files.hpp) are the one the front ends use.
#include "probes/probe_set.hpp"
#include "sim/simulation.hpp"

namespace landslide::io {

template <int D>
class Writer {
 public:
  virtual ~Writer() = default;
  virtual void snapshot(const sim::Simulation<D>& sim, int index) = 0;
  virtual void checkpoint(const sim::Simulation<D>& sim, const probes::ProbeSet<D>& probes) = 0;
};

}  // namespace landslide::io

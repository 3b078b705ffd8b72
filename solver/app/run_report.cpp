#include "run_report.hpp"

#include <cmath>
#include <cstdio>

namespace landslide::app {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

const char* status_name(sim::RunStatus s) {
  return s == sim::RunStatus::Completed ? "completed" : (s == sim::RunStatus::Stopped ? "stopped" : "failed");
}

// Minimum, maximum and last value of one column of a probe series.
struct ColumnStats {
  double min = NAN, max = NAN, last = NAN;
};
ColumnStats column_stats(const probes::Series& s, int col) {
  ColumnStats c;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    const double v = s.values[k * static_cast<std::size_t>(s.columns) + static_cast<std::size_t>(col)];
    if (!std::isfinite(v)) continue;
    c.min = std::isfinite(c.min) ? std::min(c.min, v) : v;
    c.max = std::isfinite(c.max) ? std::max(c.max, v) : v;
    c.last = v;
  }
  return c;
}

}  // namespace

std::string summary_json(const run::Simulation& sim, const run::ProbeSet& probes,
                         const sim::RunOutcome& outcome, double threshold, const std::string& result) {
  std::string o = "{";
  o += "\"result\":\"" + result + "\",\"status\":\"" + status_name(outcome.status) + "\"";
  o += ",\"particles\":{\"total\":" + std::to_string(sim.size()) + ",\"water\":" + std::to_string(sim.fluid_count()) +
       ",\"soil\":" + std::to_string(sim.soil_count()) +
       ",\"wall\":" + std::to_string(sim.size() - sim.fluid_count() - sim.soil_count()) + ",\"lost\":" + std::to_string(sim.lost_count()) + "}";
  o += ",\"water_drained\":" + std::to_string(sim.drained_count());
  o += ",\"steps\":" + std::to_string(sim.step_count()) + ",\"steps_this_run\":" + std::to_string(outcome.steps);
  o += ",\"simulated_time\":" + num(sim.time()) + ",\"wall_seconds\":" + num(outcome.wall_seconds);
  o += ",\"particle_steps_per_second\":" + num(outcome.particle_steps_per_second);
  o += ",\"wall_seconds_per_simulated_second\":" +
       num(sim.time() > 0 ? outcome.wall_seconds / sim.time() : 0.0);
  o += ",\"gauges\":{";
  bool first = true;
  for (const auto& s : probes.series()) {
    if (!s.gauge) continue;
    const auto g = run::ProbeSet::summarise(s, threshold);
    o += std::string(first ? "" : ",") + "\"" + s.name + "\":{\"x\":" + num(s.x) + ",\"max_crest\":" +
         num(g.max_crest) + ",\"sustained_crest\":" + num(g.sustained_crest) + ",\"min_trough\":" +
         num(g.min_trough) + ",\"arrival_time\":" + num(g.arrival_time) +
         ",\"samples\":" + std::to_string(s.t.size()) + "}";
    first = false;
  }
  o += "},\"probes\":{";
  first = true;
  for (const auto& s : probes.series()) {
    if (s.gauge) continue;
    o += std::string(first ? "" : ",") + "\"" + s.name + "\":{\"units\":\"" + s.units + "\",\"samples\":" +
         std::to_string(s.t.size());
    for (int c = 0; c < s.columns; ++c) {
      const auto st = column_stats(s, c);
      o += ",\"" + s.column_names[static_cast<std::size_t>(c)] + "\":{\"min\":" + num(st.min) + ",\"max\":" +
           num(st.max) + ",\"last\":" + num(st.last) + "}";
    }
    o += "}";
    first = false;
  }
  o += "}}";
  return o;
}

std::string summary_text(const run::Simulation& sim, const run::ProbeSet& probes,
                         const sim::RunOutcome& outcome, double threshold, const std::string& result) {
  char buf[512];
  std::string o;
  std::snprintf(buf, sizeof buf,
                "%s: %s, t = %.4g s in %lld steps, %.1f s wall, %.2f M particle-steps/s (%zu particles, %zu water, %zu soil)\n",
                result.c_str(), status_name(outcome.status), sim.time(), static_cast<long long>(sim.step_count()),
                outcome.wall_seconds, outcome.particle_steps_per_second / 1e6, sim.size(), sim.fluid_count(),
                sim.soil_count());
  o += buf;
  if (sim.lost_count() > 0) {
    std::snprintf(buf, sizeof buf, "  %lld particles left the domain through its open top and were removed\n",
                  static_cast<long long>(sim.lost_count()));
    o += buf;
  }
  if (sim.drained_count() > 0) {
    std::snprintf(buf, sizeof buf, "  %lld trades moved water the slide had closed round out of it (interface_drainage)\n",
                  static_cast<long long>(sim.drained_count()));
    o += buf;
  }
  for (const auto& s : probes.series()) {
    if (s.gauge) {
      const auto g = run::ProbeSet::summarise(s, threshold);
      std::snprintf(buf, sizeof buf,
                    "  gauge %-12s x = %-7.4g max crest %+.4f m (lasting 25 ms: %+.4f m)  min trough %+.4f m"
                    "  arrival %s\n",
                    s.name.c_str(), s.x, g.max_crest, g.sustained_crest, g.min_trough,
                    g.arrival_time >= 0 ? (num(g.arrival_time) + " s").c_str() : "none");
    } else {
      // The column read first: a slide front's position (not its speed), else the last one
      // (the energy's total).
      const bool front = s.kind == scene::ProbeKind::SlideFront;
      const int column = front ? 0 : s.columns - 1;
      const auto st = column_stats(s, column);
      std::snprintf(buf, sizeof buf, "  probe %-12s %s: min %.5g  max %.5g  last %.5g %s\n", s.name.c_str(),
                    s.column_names[static_cast<std::size_t>(column)].c_str(), st.min, st.max, st.last,
                    front ? "m" : s.units.c_str());
    }
    o += buf;
  }
  return o;
}

}  // namespace landslide::app

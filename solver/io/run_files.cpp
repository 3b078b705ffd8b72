#include "io/run_files.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "io/hdf5.hpp"
#include "io/result_layout.hpp"

namespace landslide::io {

namespace fs = std::filesystem;
namespace layout = result_layout;
using sph::Field;

namespace {

// gmtime_r, not gmtime: the daemon's workers write results at the same time, and gmtime's
// static buffer is shared (TSan caught two workers in it).
std::string now_iso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

std::string scenario_hash(const std::string& json) { return std::to_string(std::hash<std::string>{}(json)); }

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : layout::kListSeparator) + s;
  return out;
}

hid_t mem_type(sph::ScalarType t) {
  switch (t) {
    case sph::ScalarType::F64: return H5T_NATIVE_DOUBLE;
    case sph::ScalarType::F32: return H5T_NATIVE_FLOAT;
    case sph::ScalarType::I32: return H5T_NATIVE_INT32;
    case sph::ScalarType::U8: return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_DOUBLE;
}

void atomic_replace(const std::string& tmp, const std::string& target) {
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) throw std::runtime_error("cannot move " + tmp + " to " + target + ": " + ec.message());
}

}  // namespace

template <int D>
RunFiles<D>::RunFiles(std::string result_path, RunMetadata meta)
    : result_(std::move(result_path)), meta_(std::move(meta)) {
  const fs::path r(result_);
  snapshot_dir_ = (r.parent_path() / (r.filename().string() + ".snapshots")).string();
}

template <int D>
void RunFiles<D>::snapshot(const sim::Simulation<D>& sim, int index) {
  fs::create_directories(snapshot_dir_);
  char name[32];
  std::snprintf(name, sizeof name, "snap_%05d.h5", index);
  const std::string path = (fs::path(snapshot_dir_) / name).string();
  const auto& store = sim.particles();
  const std::size_t n = store.size();
  {
    H5Handle file = create_file(path + ".tmp");
    set_attr(file.get(), layout::kAttrTime, sim.time());
    set_attr(file.get(), layout::kAttrStep, static_cast<std::int64_t>(sim.step_count()));
    H5Handle g = create_group(file.get(), layout::kGroupParticles);
    for (const sph::FieldSpec& s : sph::kFieldTable) {
      if (!s.output || !store.has(s.field)) continue;
      const std::string field(s.name);
      if (s.components == 0) {
        // ParaView's XDMF reader wants XYZ: 2D vectors are stored with z = 0.
        write_f64_padded(g.get(), field, reinterpret_cast<const double*>(store.vec(s.field)), n, D, 3);
      } else if (s.type == sph::ScalarType::F64) {
        const auto comps = static_cast<std::size_t>(sph::ParticleStore<D>::components(s));
        write_f64(g.get(), field, store.f64(s.field), n, comps > 1 ? comps : 0);
      } else if (s.type == sph::ScalarType::I32) {
        write_i32(g.get(), field, store.i32(s.field), n);
      } else {
        write_u8(g.get(), field, store.u8(s.field), n);
      }
    }
  }
  atomic_replace(path + ".tmp", path);
  const std::string rel = (fs::path(fs::path(snapshot_dir_).filename()) / name).string();
  snapshots_.push_back({index, sim.time(), n, rel, store.has(Field::Stress)});
  write_xdmf();
}

template <int D>
void RunFiles<D>::write_xdmf() const {
  const std::string path = result_.substr(0, result_.size() - (result_.ends_with(".h5") ? 3 : 0)) + ".xdmf";
  std::ofstream x(path + ".tmp");
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
       "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const bool soil = !snapshots_.empty() && snapshots_.front().soil;
  for (const auto& s : snapshots_) {
    const std::string n = std::to_string(s.particles);
    x << "   <Grid Name=\"snap" << s.index << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << s.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n"
      << "     <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << s.file
      << ":/" << layout::kGroupParticles << "/position</DataItem>\n    </Geometry>\n";
    for (const sph::FieldSpec& f : sph::kFieldTable) {
      if (!f.output || f.field == Field::Position || (f.group == sph::FieldGroup::Soil && !soil)) continue;
      const bool vector = f.components == 0;
      const int comps = sph::ParticleStore<D>::components(f);
      // A stress tensor is a per-point matrix of its packed components (stress_tensor.hpp).
      const bool matrix = !vector && comps > 1;
      const bool real = f.type == sph::ScalarType::F64 || f.type == sph::ScalarType::F32;
      const char* number = real ? "Float" : (f.type == sph::ScalarType::I32 ? "Int" : "UChar");
      const int precision = static_cast<int>(sph::scalar_bytes(f.type));
      const std::string dims = vector ? " 3" : (matrix ? " " + std::to_string(comps) : "");
      x << "    <Attribute Name=\"" << f.name << "\" AttributeType=\""
        << (vector ? "Vector" : (matrix ? "Matrix" : "Scalar")) << "\" Center=\"Node\">\n     <DataItem Dimensions=\"" << n
        << dims << "\" NumberType=\""
        << number << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << s.file << ":/" << layout::kGroupParticles
        << "/" << f.name
        << "</DataItem>\n    </Attribute>\n";
    }
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  x.close();
  atomic_replace(path + ".tmp", path);
}

template <int D>
void RunFiles<D>::checkpoint(const sim::Simulation<D>& sim, const probes::ProbeSet<D>& probes) {
  const std::string path = checkpoint_path();
  const auto& store = sim.particles();
  {
    H5Handle file = create_file(path + ".tmp");
    set_attr(file.get(), "format", std::string("landslide-checkpoint/1"));
    set_attr(file.get(), "scenario_hash", scenario_hash(meta_.scenario.json));
    if (!meta_.scenario.resume_json.empty()) {
      set_attr(file.get(), "resume_hash", scenario_hash(meta_.scenario.resume_json));
    }
    set_attr(file.get(), "time", sim.time());
    set_attr(file.get(), "dt", sim.dt());
    set_attr(file.get(), "step", static_cast<std::int64_t>(sim.step_count()));
    set_attr(file.get(), "water_drained", sim.drained_count());
    set_attr(file.get(), "particles", static_cast<std::int64_t>(store.size()));
    set_attr(file.get(), "dimension", static_cast<std::int64_t>(D));
    H5Handle fields = create_group(file.get(), "fields");
    for (const sph::FieldSpec& s : sph::kFieldTable) {
      if (!s.checkpoint || !store.has(s.field)) continue;
      // Stored as raw elements (vectors flattened), read back into the same layout.
      const std::size_t elems = store.size() * static_cast<std::size_t>(sph::ParticleStore<D>::components(s));
      const std::string name(s.name);
      if (s.type == sph::ScalarType::F64) write_f64(fields.get(), name, reinterpret_cast<const double*>(store.raw(s.field)), elems);
      else if (s.type == sph::ScalarType::F32) write_f32(fields.get(), name, reinterpret_cast<const float*>(store.raw(s.field)), elems);
      else if (s.type == sph::ScalarType::I32) write_i32(fields.get(), name, store.i32(s.field), elems);
      else write_u8(fields.get(), name, store.u8(s.field), elems);
    }
    H5Handle pg = create_group(file.get(), "probes");
    for (std::size_t k = 0; k < probes.series().size(); ++k) {
      const auto& s = probes.series()[k];
      H5Handle g = create_group(pg.get(), std::to_string(k));
      set_attr(g.get(), "name", s.name);
      set_attr(g.get(), "taken", static_cast<std::int64_t>(s.taken));
      write_f64(g.get(), "t", s.t.data(), s.t.size());
      write_f64(g.get(), "values", s.values.data(), s.values.size());
    }
  }
  atomic_replace(path + ".tmp", path);
}

template <int D>
void restore_checkpoint(const std::string& path, const RunMetadata& meta, sim::Simulation<D>& sim,
                        probes::ProbeSet<D>& probes) {
  H5Handle file = open_file_read(path);
  if (get_attr_str(file.get(), "format") != "landslide-checkpoint/1") {
    throw std::runtime_error(path + " is not a landslide checkpoint");
  }
  // Checkpoints from before resume_hash existed hold only the whole scenario's hash.
  const bool same = get_attr_str(file.get(), "scenario_hash") == scenario_hash(meta.scenario.json);
  const bool resumable = !meta.scenario.resume_json.empty() && has_attr(file.get(), "resume_hash") &&
                         get_attr_str(file.get(), "resume_hash") == scenario_hash(meta.scenario.resume_json);
  if (!same && !resumable) {
    throw std::runtime_error(path +
                             " was written for a different scenario (only run.end_time, run.output_interval, "
                             "run.checkpoint_interval and run.threads may differ)");
  }
  auto& store = sim.particles();
  if (get_attr_i64(file.get(), "particles") != static_cast<std::int64_t>(store.size()) ||
      get_attr_i64(file.get(), "dimension") != D) {
    throw std::runtime_error(path + " holds a different number of particles");
  }
  H5Handle fields = open_group(file.get(), "fields");
  for (const sph::FieldSpec& s : sph::kFieldTable) {
    if (!s.checkpoint || !store.has(s.field)) continue;
    const std::size_t elems = store.size() * static_cast<std::size_t>(sph::ParticleStore<D>::components(s));
    read_into(fields.get(), std::string(s.name), mem_type(s.type), store.raw(s.field), elems);
  }
  H5Handle pg = open_group(file.get(), "probes");
  for (std::size_t k = 0; k < probes.series().size(); ++k) {
    auto& s = probes.series()[k];
    H5Handle g = open_group(pg.get(), std::to_string(k));
    if (get_attr_str(g.get(), "name") != s.name) throw std::runtime_error(path + ": probe list differs");
    s.taken = get_attr_i64(g.get(), "taken");
    s.t = read_f64(g.get(), "t");
    s.values = read_f64(g.get(), "values");
  }
  // Checkpoints from before the drainage (2026-12-24) have no count: none had drained.
  const std::int64_t drained = has_attr(file.get(), "water_drained") ? get_attr_i64(file.get(), "water_drained") : 0;
  sim.restore(get_attr_f64(file.get(), "time"), get_attr_f64(file.get(), "dt"), get_attr_i64(file.get(), "step"), drained);
}

template <int D>
void RunFiles<D>::write_result(const sim::Simulation<D>& sim, const probes::ProbeSet<D>& probes,
                               const sim::RunOutcome& outcome, double threshold) const {
  const std::string tmp = result_ + ".tmp";
  {
    H5Handle file = create_file(tmp);
    const hid_t f = file.get();
    const auto& c = sim.config();
    set_attr(f, layout::kAttrFormatVersion, std::string(layout::kResultFormat));
    set_attr(f, layout::kAttrSolverVersion, meta_.solver_version);
    set_attr(f, layout::kAttrScenario, meta_.scenario.json);
    set_attr(f, layout::kAttrScenarioName, meta_.scenario.name);
    set_attr(f, layout::kAttrCreated, now_iso8601());
    const bool completed = outcome.status == sim::RunStatus::Completed;
    set_attr(f, layout::kAttrStatus, std::string(completed ? layout::kStatusCompleted : layout::kStatusStopped));
    set_attr(f, layout::kAttrWallSeconds, outcome.wall_seconds);
    set_attr(f, layout::kAttrSteps, static_cast<std::int64_t>(sim.step_count()));
    set_attr(f, layout::kAttrSimulatedTime, sim.time());
    set_attr(f, layout::kAttrParticles, static_cast<std::int64_t>(sim.size()));
    set_attr(f, layout::kAttrWaterParticles, static_cast<std::int64_t>(sim.fluid_count()));
    set_attr(f, layout::kAttrLostParticles, static_cast<std::int64_t>(sim.lost_count()));
    set_attr(f, layout::kAttrWaterDrained, sim.drained_count());
    set_attr(f, layout::kAttrParticleStepsPerSecond, outcome.particle_steps_per_second);
    set_attr(f, layout::kAttrPhysics, join(meta_.physics));
    set_attr(f, layout::kAttrKernel, meta_.kernel);
    set_attr(f, layout::kAttrIntegrator, meta_.integrator);
    set_attr(f, layout::kAttrDx, c.dx);
    set_attr(f, layout::kAttrSmoothingLength, c.h);
    set_attr(f, layout::kAttrSoundSpeed, c.water.c0);
    set_attr(f, layout::kAttrStillWaterLevel, c.still_water_level);

    H5Handle gauges = create_group(f, layout::kGroupGauges);
    H5Handle probe_group = create_group(f, layout::kGroupProbes);
    for (const auto& s : probes.series()) {
      H5Handle g = create_group(s.gauge ? gauges.get() : probe_group.get(), s.name);
      write_f64(g.get(), layout::kDatasetTime, s.t.data(), s.t.size());
      if (s.gauge) {
        write_f64(g.get(), layout::kDatasetEta, s.values.data(), s.t.size());
        set_attr(g.get(), layout::kAttrX, s.x);
        const auto sum = probes::ProbeSet<D>::summarise(s, threshold);
        set_attr(g.get(), layout::kAttrMaxCrest, sum.max_crest);
        set_attr(g.get(), layout::kAttrSustainedCrest, sum.sustained_crest);
        set_attr(g.get(), layout::kAttrMinTrough, sum.min_trough);
        set_attr(g.get(), layout::kAttrArrivalTime, sum.arrival_time);
        set_attr(g.get(), layout::kAttrArrivalThreshold, sum.threshold);
        set_attr(g.get(), layout::kAttrUnits, std::string("m"));
      } else {
        write_f64(g.get(), layout::kDatasetValue, s.values.data(), s.t.size(),
                  s.columns > 1 ? static_cast<std::size_t>(s.columns) : 0);
        set_attr(g.get(), layout::kAttrUnits, s.units);
        set_attr(g.get(), layout::kAttrColumns, join(s.column_names));
      }
    }
    H5Handle snaps = create_group(f, layout::kGroupSnapshots);
    const std::string target = std::string("/") + layout::kGroupParticles;
    for (const auto& s : snapshots_) {
      const std::string link = std::to_string(s.index);
      H5Lcreate_external(s.file.c_str(), target.c_str(), snaps.get(), link.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    }
  }
  atomic_replace(tmp, result_);
}

template class RunFiles<2>;
template class RunFiles<3>;
template void restore_checkpoint<2>(const std::string&, const RunMetadata&, sim::Simulation<2>&, probes::ProbeSet<2>&);
template void restore_checkpoint<3>(const std::string&, const RunMetadata&, sim::Simulation<3>&, probes::ProbeSet<3>&);

}  // namespace landslide::io

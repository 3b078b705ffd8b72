#pragma once
// The layout of a result file (RESULT.h5) and of its snapshot files, in one place: the writer
// (run_files.cpp) and the reader (result_reader.hpp) take every name from here, and the
// Python client's landslide_client/result_layout.py spells the same names (a test compares
// the two: tests/python_client/test_result_layout.py).
//
//   /                        kAttr* below: format, solver, scenario, the run's totals, numerics
//   /gauges/<name>/t, /eta   attributes x, max_crest, sustained_crest, min_trough, arrival_time,
//                            arrival_threshold, units
//   /probes/<name>/t, /value value: samples × columns (1-D for one column); attributes units,
//                            columns (the column names, kListSeparator between them)
//   /snapshots/<k>           an external link to /particles in snapshot k's own file
// A snapshot file: attributes time and step, and /particles/<field> for every output field of
// sph::kFieldTable. (The checkpoint's layout is the solver's own: run_files.cpp writes and
// reads it.)
namespace landslide::io::result_layout {

inline constexpr char kResultFormat[] = "landslide-result/1";

// Attributes of the root group.
inline constexpr char kAttrFormatVersion[] = "format_version";  // kResultFormat
inline constexpr char kAttrSolverVersion[] = "solver_version";
inline constexpr char kAttrScenario[] = "scenario";  // protobuf JSON, as submitted
inline constexpr char kAttrScenarioName[] = "scenario_name";
inline constexpr char kAttrCreated[] = "created";  // ISO 8601, UTC
inline constexpr char kAttrStatus[] = "status";    // kStatusCompleted or kStatusStopped
inline constexpr char kAttrWallSeconds[] = "wall_seconds";
inline constexpr char kAttrSteps[] = "steps";
inline constexpr char kAttrSimulatedTime[] = "simulated_time";
inline constexpr char kAttrParticles[] = "particles";
inline constexpr char kAttrWaterParticles[] = "water_particles";
inline constexpr char kAttrLostParticles[] = "lost_particles";
inline constexpr char kAttrWaterDrained[] = "water_drained";
inline constexpr char kAttrParticleStepsPerSecond[] = "particle_steps_per_second";
inline constexpr char kAttrPhysics[] = "physics";  // the active terms, kListSeparator between them
inline constexpr char kAttrKernel[] = "kernel";
inline constexpr char kAttrIntegrator[] = "integrator";
inline constexpr char kAttrDx[] = "dx";
inline constexpr char kAttrSmoothingLength[] = "smoothing_length";
inline constexpr char kAttrSoundSpeed[] = "sound_speed";
inline constexpr char kAttrStillWaterLevel[] = "still_water_level";

inline constexpr char kStatusCompleted[] = "completed";
inline constexpr char kStatusStopped[] = "stopped";

// Groups of the root, one subgroup per series (named as the scene names it) or snapshot (k).
inline constexpr char kGroupGauges[] = "gauges";
inline constexpr char kGroupProbes[] = "probes";
inline constexpr char kGroupSnapshots[] = "snapshots";

// Datasets of a series.
inline constexpr char kDatasetTime[] = "t";
inline constexpr char kDatasetEta[] = "eta";      // a gauge's η, m
inline constexpr char kDatasetValue[] = "value";  // a probe's readings

// Attributes of a series.
inline constexpr char kAttrX[] = "x";  // a gauge's position, m
inline constexpr char kAttrMaxCrest[] = "max_crest";
inline constexpr char kAttrSustainedCrest[] = "sustained_crest";
inline constexpr char kAttrMinTrough[] = "min_trough";
inline constexpr char kAttrArrivalTime[] = "arrival_time";
inline constexpr char kAttrArrivalThreshold[] = "arrival_threshold";
inline constexpr char kAttrUnits[] = "units";
inline constexpr char kAttrColumns[] = "columns";

inline constexpr char kListSeparator[] = "; ";

// A snapshot file.
inline constexpr char kGroupParticles[] = "particles";
inline constexpr char kAttrTime[] = "time";
inline constexpr char kAttrStep[] = "step";

}  // namespace landslide::io::result_layout

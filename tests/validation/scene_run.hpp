#pragma once
// Runs a bundled scene (with overrides) through the same path as landslide-solve, for the
// validation tests: load, validate, set up, run.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "probes/probe_set.hpp"
#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"
#include "run/loop.hpp"
#include "sim/setup.hpp"

namespace landslide::testing {

inline std::string source_path(const std::string& rel) {
  return (std::filesystem::path(LANDSLIDE_SOURCE_DIR) / rel).string();
}

struct SceneRun {
  std::unique_ptr<sim::Simulation<2>> sim;
  std::unique_ptr<probes::ProbeSet<2>> probes;
  sim::RunOutcome outcome;
  sim::Config<2> config;

  const probes::Series& series(const std::string& name) const {
    for (const auto& s : probes->series()) {
      if (s.name == name) return s;
    }
    throw std::runtime_error("no probe " + name);
  }
};

// Sets the scene up (asserting it is valid) without running it.
inline SceneRun prepare_scene(const std::string& rel, const std::vector<std::string>& overrides, int threads = 1) {
  const auto loaded = scenefile::load_scene_file(source_path(rel), overrides);
  if (!loaded.ok()) throw std::runtime_error(scenefile::format_issue(loaded.issues.front()));
  const auto scene = scenefile::to_scene(loaded.scenario);
  const auto report = scene::validate(scene);
  if (!report.valid()) throw std::runtime_error(report.issues.front().field_path + ": " + report.issues.front().message);
  auto setup = sim::setup_2d(scene, threads);
  SceneRun r;
  r.config = setup.config;
  r.sim = std::make_unique<sim::Simulation<2>>(setup.config, std::move(setup.particles));
  r.probes = std::make_unique<probes::ProbeSet<2>>(setup.config);
  return r;
}

// Plants a pocket of water in a slide: the soil particle nearest soil_at trades places with the
// water particle nearest water_at (give both at one height, so the pocket has the pressure of
// where it came from). Returns the water particle's id.
inline std::int32_t plant_water_pocket(SceneRun& r, const sph::Vec<2>& soil_at, const sph::Vec<2>& water_at) {
  auto& store = r.sim->particles();
  sph::Vec<2>* x = store.vec(sph::Field::Position);
  const std::uint8_t* phase = store.u8(sph::Field::Phase);
  auto nearest = [&](scene::Phase ph, const sph::Vec<2>& at) {
    std::size_t best = store.size();
    for (std::size_t i = 0; i < store.size(); ++i) {
      if (phase[i] == static_cast<std::uint8_t>(ph) &&
          (best == store.size() || (x[i] - at).squaredNorm() < (x[best] - at).squaredNorm())) {
        best = i;
      }
    }
    return best;
  };
  const std::size_t grain = nearest(scene::Phase::Soil, soil_at), water = nearest(scene::Phase::Water, water_at);
  std::swap(x[grain], x[water]);
  return store.i32(sph::Field::Id)[water];
}

inline SceneRun run_scene(const std::string& rel, const std::vector<std::string>& overrides, int threads = 1,
                          io::Writer<2>* output = nullptr) {
  SceneRun r = prepare_scene(rel, overrides, threads);
  run::Observer<2> quiet;
  r.outcome = run::loop(*r.sim, *r.probes, output, quiet);
  return r;
}

}  // namespace landslide::testing

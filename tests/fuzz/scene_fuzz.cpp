// Fuzz target: YAML bytes -> scene file parser -> translation -> validation (with the
// estimate's particle layout). Limits are small so that each input stays fast.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto loaded = landslide::scenefile::parse_scene_yaml(text);
  if (!loaded.ok()) return 0;
  landslide::scene::Limits limits;
  limits.max_particles = 20'000;
  const auto report = landslide::scenefile::validate_scenario(loaded.scenario, limits);
  // Use the result so the work cannot be optimised away.
  return report.valid() && report.estimate().total_particles() < 0 ? 1 : 0;
}

#pragma once
// Validation of the slides: geometry, overlap, and each material's physical ranges.
#include "scene/checker.hpp"
#include "scene/scene.hpp"
#include "scene/validate_geometry.hpp"

namespace landslide::scene {

void check_slides(Checker& c, GeometryChecker& g, const Scene& s);

}  // namespace landslide::scene

#pragma once
// Geometry checks shared by the validation of walls, water, slides and probes.
#include <string>

#include "scene/checker.hpp"
#include "scene/scene.hpp"

namespace landslide::scene {

// Bounds that keep validation itself cheap (self-intersection tests are quadratic).
inline constexpr std::size_t kMaxVertices = 4096;  // per polygon or polyline
inline constexpr std::size_t kMaxBodies = 256;     // walls, water regions, slides, each

class GeometryChecker {
 public:
  GeometryChecker(Checker& c, const Scene& scene) : c_(c), scene_(scene) {}

  // Finite, z = 0 in 2D, and (when the domain is valid) inside it.
  bool point(const std::string& path, const Vec3& p, bool must_be_inside = true);
  bool vector(const std::string& path, const Vec3& v);  // finite, z = 0 in 2D
  bool box(const std::string& path, const Box& b, bool must_be_inside = true);
  // `path` names the polygon message, e.g. "slides[0].region.polygon".
  bool polygon(const std::string& path, const Polygon& p);
  bool polyline(const std::string& path, const Polyline& p);
  // `path` names the Region message; `what` is used in "required" messages.
  bool region(const std::string& path, const Region& r);

  bool domain_ok() const { return domain_ok_; }
  void set_domain_ok(bool ok) { domain_ok_ = ok; }

 private:
  Checker& c_;
  const Scene& scene_;
  bool domain_ok_ = false;
};

}  // namespace landslide::scene

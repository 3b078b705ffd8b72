#include "geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landslide::geometry {
namespace {

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// Orientation of c relative to the directed line a -> b: +1 left, -1 right, 0 collinear.
// The tolerance is relative to the segment lengths so that scenes in mm and km behave alike.
int orientation(const Point& a, const Point& b, const Point& c) {
  const double v = cross(b - a, c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  const double eps = 1e-12 * scale;
  if (v > eps) return 1;
  if (v < -eps) return -1;
  return 0;
}

bool on_segment(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x(), b.x()) - 1e-15 <= p.x() && p.x() <= std::max(a.x(), b.x()) + 1e-15 &&
         std::min(a.y(), b.y()) - 1e-15 <= p.y() && p.y() <= std::max(a.y(), b.y()) + 1e-15;
}

// Adjacent edges share one vertex; they are a defect only when they fold back on each other.
bool adjacent_edges_overlap(const Point& shared, const Point& other_a, const Point& other_b) {
  if (orientation(other_a, shared, other_b) != 0) return false;
  return (other_a - shared).dot(other_b - shared) > 0.0;
}

}  // namespace

double signed_area(const std::vector<Point>& polygon) {
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) a += cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * a;
}

bool contains(const std::vector<Point>& polygon, const Point& p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

std::optional<EdgePair> find_self_intersection(const std::vector<Point>& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = poly[i];
    const Point& b = poly[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point& c = poly[j];
      const Point& d = poly[(j + 1) % n];
      const bool adjacent_next = (j == i + 1);
      const bool adjacent_wrap = (i == 0 && j == n - 1);
      if (adjacent_next) {
        if (adjacent_edges_overlap(b, a, d)) return EdgePair{i, j};
      } else if (adjacent_wrap) {
        if (adjacent_edges_overlap(a, b, c)) return EdgePair{i, j};
      } else if (segments_intersect(a, b, c, d)) {
        return EdgePair{i, j};
      }
    }
  }
  return std::nullopt;
}

std::optional<EdgePair> find_polyline_self_intersection(const std::vector<Point>& line) {
  if (line.size() < 3) return std::nullopt;
  const std::size_t segments = line.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    for (std::size_t j = i + 1; j < segments; ++j) {
      if (j == i + 1) {
        if (adjacent_edges_overlap(line[j], line[i], line[j + 1])) return EdgePair{i, j};
      } else if (segments_intersect(line[i], line[i + 1], line[j], line[j + 1])) {
        return EdgePair{i, j};
      }
    }
  }
  return std::nullopt;
}

bool polygons_overlap(const std::vector<Point>& a, const std::vector<Point>& b) {
  const std::size_t na = a.size(), nb = b.size();
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const Point &p = a[i], &q = a[(i + 1) % na], &r = b[j], &s = b[(j + 1) % nb];
      const int o1 = orientation(p, q, r), o2 = orientation(p, q, s);
      const int o3 = orientation(r, s, p), o4 = orientation(r, s, q);
      if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
    }
  }
  // No proper crossing: overlap only if one lies inside the other. Test edge midpoints,
  // which avoids the ambiguity of shared vertices.
  auto mid_inside = [](const std::vector<Point>& inner, const std::vector<Point>& outer) {
    const std::size_t n = inner.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point m = 0.5 * (inner[i] + inner[(i + 1) % n]);
      const Point c = m + 1e-9 * (inner[(i + 2) % n] - m);  // nudge off shared edges
      if (contains(outer, m) && contains(outer, c)) return true;
    }
    return false;
  };
  return mid_inside(a, b) || mid_inside(b, a);
}

double distance_to_segment(const Point& p, const Point& a, const Point& b, double* t_out) {
  const Point ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  if (t_out) *t_out = t;
  return (p - (a + t * ab)).norm();
}

double signed_distance_to_polyline(const Point& p, const std::vector<Point>& line, bool* beyond_end) {
  double best = std::numeric_limits<double>::infinity();
  double sign = 1.0;
  bool past_end = false;
  auto right_normal = [&](std::size_t seg) {
    const Point d = (line[seg + 1] - line[seg]).normalized();
    return Point(d.y(), -d.x());
  };
  for (std::size_t s = 0; s + 1 < line.size(); ++s) {
    double t = 0.0;
    const double d = distance_to_segment(p, line[s], line[s + 1], &t);
    if (d >= best) continue;
    best = d;
    Point n = right_normal(s);
    Point anchor = line[s] + t * (line[s + 1] - line[s]);
    // At an interior vertex use the pseudo-normal of both adjacent edges.
    if (t <= 0.0 && s > 0) n += right_normal(s - 1);
    if (t >= 1.0 && s + 2 < line.size()) n += right_normal(s + 1);
    sign = (p - anchor).dot(n) >= 0.0 ? 1.0 : -1.0;
    const Point seg = line[s + 1] - line[s];
    const double raw_t = (p - line[s]).dot(seg) / seg.squaredNorm();
    past_end = (s == 0 && raw_t < 0.0) || (s + 2 == line.size() && raw_t > 1.0);
  }
  if (beyond_end) *beyond_end = past_end;
  return sign * best;
}

Bounds bounds(const std::vector<Point>& pts) {
  Bounds b{Point::Constant(std::numeric_limits<double>::infinity()),
           Point::Constant(-std::numeric_limits<double>::infinity())};
  for (const Point& p : pts) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

}  // namespace landslide::geometry

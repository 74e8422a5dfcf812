#include "core/geometry.h"

#include <algorithm>
#include <cmath>

namespace fieldcov::core {

namespace {
int sign(double v) { return (v > 0.0) - (v < 0.0); }

double cross(const Point& u, const Point& v) { return u.x() * v.y() - u.y() * v.x(); }

// p is known to be collinear with a and b: is it within their bounding box?
bool within_box(const Point& p, const Point& a, const Point& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace

double orientation(const Point& a, const Point& b, const Point& c) { return cross(b - a, c - a); }

double signed_area(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return 0.0;
  // Relative to the first vertex, so large coordinates lose less precision.
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    twice += cross(polygon[i] - polygon[0], polygon[i + 1] - polygon[0]);
  }
  return 0.5 * twice;
}

bool point_on_segment(const Point& p, const Point& a, const Point& b) {
  return orientation(a, b, p) == 0.0 && within_box(p, a, b);
}

bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = sign(orientation(a, b, c));
  const int o2 = sign(orientation(a, b, d));
  const int o3 = sign(orientation(c, d, a));
  const int o4 = sign(orientation(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within_box(c, a, b)) || (o2 == 0 && within_box(d, a, b)) ||
         (o3 == 0 && within_box(a, c, d)) || (o4 == 0 && within_box(b, c, d));
}

bool segments_cross(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = sign(orientation(a, b, c));
  const int o2 = sign(orientation(a, b, d));
  const int o3 = sign(orientation(c, d, a));
  const int o4 = sign(orientation(c, d, b));
  return o1 * o2 < 0 && o3 * o4 < 0;
}

std::optional<std::pair<std::size_t, std::size_t>> find_self_intersection(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return std::nullopt;
  auto at = [&](std::size_t i) -> const Point& { return polygon[i % n]; };
  for (std::size_t i = 0; i < n; ++i) {
    // Adjacent edges i and i + 1 share vertex i + 1; they overlap when they fold back collinearly.
    const Point& p = at(i);
    const Point& q = at(i + 1);
    const Point& r = at(i + 2);
    if (orientation(p, q, r) == 0.0 && (p - q).dot(r - q) > 0.0) return std::pair{i, (i + 1) % n};
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the wrap-around
      if (segments_intersect(at(i), at(i + 1), at(j), at(j + 1))) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

bool is_simple(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) return false;
    }
  }
  return !is_collinear(polygon) && !find_self_intersection(polygon);
}

bool is_collinear(const Polygon& polygon) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    for (std::size_t j = i + 1; j < polygon.size(); ++j) {
      if (orientation(polygon[0], polygon[i], polygon[j]) != 0.0) return false;
    }
  }
  return true;
}

bool point_in_polygon(const Point& p, const Polygon& polygon) {
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if (point_on_segment(p, a, b)) return true;
    // Half-open rule on y so a ray through a vertex counts once.
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool polygon_within(const Polygon& inner, const Polygon& outer) {
  const std::size_t n = inner.size();
  const std::size_t m = outer.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = inner[i];
    const Point& b = inner[(i + 1) % n];
    if (!point_in_polygon(a, outer) || !point_in_polygon(0.5 * (a + b), outer)) return false;
    for (std::size_t j = 0; j < m; ++j) {
      if (segments_cross(a, b, outer[j], outer[(j + 1) % m])) return false;
    }
  }
  return true;
}

Polygon counter_clockwise(Polygon polygon) {
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

}  // namespace fieldcov::core

#pragma once
// Plane geometry on metric polygons (metres, x right, y up). Exact predicates on doubles: no
// tolerances, so results are the same on every machine.
#include <cstddef>
#include <optional>
#include <utility>

#include "core/scenario.h"

namespace fieldcov::core {

/// z of the cross product (b - a) x (c - a), in m^2: > 0 when a, b, c turn counter-clockwise.
double orientation(const Point& a, const Point& b, const Point& c);

/// Signed area in m^2 (shoelace formula): positive for counter-clockwise vertex order.
double signed_area(const Polygon& polygon);

/// Whether closed segments ab and cd (metres) share at least one point (touching counts).
bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d);

/// Whether segments ab and cd cross at a single point interior to both (touching does not count).
bool segments_cross(const Point& a, const Point& b, const Point& c, const Point& d);

/// Whether p lies on the closed segment ab (metres).
bool point_on_segment(const Point& p, const Point& a, const Point& b);

/// Two edges that make a polygon non-simple, as edge indices (edge i runs from vertex i to vertex
/// i + 1, wrapping): non-adjacent edges that touch, or adjacent edges that fold back onto each
/// other. Empty when no such pair exists.
std::optional<std::pair<std::size_t, std::size_t>> find_self_intersection(const Polygon& polygon);

/// Whether the polygon is simple: at least 3 vertices, no repeated vertex, no two non-adjacent
/// edges touching and no adjacent edges overlapping.
bool is_simple(const Polygon& polygon);

/// Whether all vertices lie on one line (zero area however they are ordered).
bool is_collinear(const Polygon& polygon);

/// Whether p (metres) lies inside the polygon or on its boundary (even-odd rule).
bool point_in_polygon(const Point& p, const Polygon& polygon);

/// Whether `inner` lies within `outer` (boundaries may touch): every vertex and every edge
/// midpoint of `inner` is inside or on `outer` and no edges cross.
bool polygon_within(const Polygon& inner, const Polygon& outer);

/// The same polygon with counter-clockwise vertex order (reversed when its signed area is < 0).
Polygon counter_clockwise(Polygon polygon);

}  // namespace fieldcov::core

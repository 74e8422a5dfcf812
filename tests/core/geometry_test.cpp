#include "core/geometry.h"

#include <gtest/gtest.h>

namespace fieldcov::core {
namespace {

const Polygon kSquareCcw{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
const Polygon kBowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
// An L: a 3 x 3 square with its upper-right 2 x 2 quarter cut away (area 5), counter-clockwise.
const Polygon kL{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};

TEST(Geometry, SignedAreaFollowsWinding) {
  EXPECT_DOUBLE_EQ(signed_area(kSquareCcw), 4.0);
  const Polygon cw(kSquareCcw.rbegin(), kSquareCcw.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), -4.0);
  EXPECT_DOUBLE_EQ(signed_area(kL), 5.0);
  EXPECT_DOUBLE_EQ(signed_area(Polygon{{0, 0}, {1, 1}}), 0.0);
  EXPECT_DOUBLE_EQ(signed_area(Polygon{{1e6, 1e6}, {1e6 + 1, 1e6}, {1e6, 1e6 + 1}}), 0.5);
}

TEST(Geometry, CounterClockwiseReversesOnlyClockwise) {
  const Polygon cw(kSquareCcw.rbegin(), kSquareCcw.rend());
  const Polygon fixed = counter_clockwise(cw);
  EXPECT_GT(signed_area(fixed), 0.0);
  EXPECT_EQ(fixed, kSquareCcw);
  EXPECT_EQ(counter_clockwise(kL), kL);
}

TEST(Geometry, SegmentsIntersect) {
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));   // proper crossing
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));   // touching at an end
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));   // collinear overlap
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));  // collinear, apart
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {0, 1}, {0.4, 0.6}));
  EXPECT_TRUE(segments_cross({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(segments_cross({0, 0}, {2, 0}, {1, 0}, {1, 5}));
}

TEST(Geometry, SimpleVersusBowtie) {
  EXPECT_TRUE(is_simple(kSquareCcw));
  EXPECT_TRUE(is_simple(kL));
  EXPECT_FALSE(is_simple(kBowtie));
  const auto crossing = find_self_intersection(kBowtie);
  ASSERT_TRUE(crossing.has_value());
  EXPECT_EQ(crossing->first, 0u);
  EXPECT_EQ(crossing->second, 2u);
  EXPECT_FALSE(find_self_intersection(kL).has_value());
  // Degenerate: too few vertices, a repeated vertex, all collinear, a fold-back.
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {1, 0}}));
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {1, 0}, {1, 1}, {1, 0}, {0, 1}}));
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_TRUE(is_collinear(Polygon{{0, 0}, {1, 1}, {3, 3}}));
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {4, 0}, {2, 0}, {2, 3}}));
  // A vertex touching a non-adjacent edge.
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));
}

TEST(Geometry, PointInConcavePolygon) {
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, kL));
  EXPECT_TRUE(point_in_polygon({2.5, 0.5}, kL));
  EXPECT_TRUE(point_in_polygon({0.5, 2.5}, kL));
  EXPECT_FALSE(point_in_polygon({2, 2}, kL));  // in the cut-away quarter
  EXPECT_FALSE(point_in_polygon({-0.1, 0.5}, kL));
  EXPECT_FALSE(point_in_polygon({3.5, 0.5}, kL));
  // The boundary counts as inside, vertices included.
  EXPECT_TRUE(point_in_polygon({1, 2}, kL));
  EXPECT_TRUE(point_in_polygon({3, 1}, kL));
  EXPECT_TRUE(point_in_polygon({0, 0}, kL));
  // A ray through a vertex counts it once.
  EXPECT_TRUE(point_in_polygon({0.5, 1}, kL));
  EXPECT_FALSE(point_in_polygon({-1, 1}, kL));
}

TEST(Geometry, PolygonWithin) {
  EXPECT_TRUE(polygon_within(Polygon{{0.2, 0.2}, {0.8, 0.2}, {0.5, 2.5}}, kL));
  EXPECT_TRUE(polygon_within(kSquareCcw, kSquareCcw));  // touching is allowed
  // All vertices inside, but the edge cuts across the missing quarter.
  EXPECT_FALSE(polygon_within(Polygon{{2.5, 0.5}, {0.5, 2.5}, {0.5, 0.5}}, kL));
  EXPECT_FALSE(polygon_within(Polygon{{2, 2}, {5, 2}, {5, 5}}, kSquareCcw));
}

}  // namespace
}  // namespace fieldcov::core

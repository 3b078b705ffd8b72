#include "geometry/polygon.hpp"

#include <gtest/gtest.h>

namespace landslide::geometry {
namespace {

const std::vector<Point> kSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

TEST(Polygon, SignedAreaFollowsOrientation) {
  EXPECT_DOUBLE_EQ(signed_area(kSquare), 1.0);
  const std::vector<Point> cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_DOUBLE_EQ(signed_area(cw), -1.0);
  const std::vector<Point> tri{{0, 0}, {2, 0}, {0, 3}};
  EXPECT_DOUBLE_EQ(signed_area(tri), 3.0);
}

TEST(Polygon, ContainsInsideAndOutside) {
  EXPECT_TRUE(contains(kSquare, {0.5, 0.5}));
  EXPECT_FALSE(contains(kSquare, {1.5, 0.5}));
  EXPECT_FALSE(contains(kSquare, {0.5, -0.1}));
  const std::vector<Point> concave{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_FALSE(contains(concave, {1.5, 2.0}));  // in the notch
  EXPECT_TRUE(contains(concave, {0.5, 2.0}));
}

TEST(Polygon, SimplePolygonsHaveNoSelfIntersection) {
  EXPECT_FALSE(find_self_intersection(kSquare));
  const std::vector<Point> tri{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_FALSE(find_self_intersection(tri));
}

TEST(Polygon, BowTieSelfIntersects) {
  const std::vector<Point> bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const auto hit = find_self_intersection(bowtie);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->first, 0u);
  EXPECT_EQ(hit->second, 2u);
}

TEST(Polygon, SpikeFoldingBackIsADefect) {
  const std::vector<Point> spike{{0, 0}, {2, 0}, {1, 0}, {1, 1}};
  EXPECT_TRUE(find_self_intersection(spike));
}

TEST(Polygon, OverlapDetectsCrossingAndContainment) {
  const std::vector<Point> shifted{{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}};
  EXPECT_TRUE(polygons_overlap(kSquare, shifted));
  const std::vector<Point> inner{{0.2, 0.2}, {0.4, 0.2}, {0.4, 0.4}};
  EXPECT_TRUE(polygons_overlap(kSquare, inner));
  EXPECT_TRUE(polygons_overlap(inner, kSquare));
  const std::vector<Point> neighbour{{1, 0}, {2, 0}, {2, 1}, {1, 1}};  // shares an edge
  EXPECT_FALSE(polygons_overlap(kSquare, neighbour));
  const std::vector<Point> far{{5, 5}, {6, 5}, {6, 6}};
  EXPECT_FALSE(polygons_overlap(kSquare, far));
}

TEST(Polyline, SelfIntersection) {
  const std::vector<Point> tank{{0, 1}, {0, 0}, {1, 0}, {1, 1}};
  EXPECT_FALSE(find_polyline_self_intersection(tank));
  const std::vector<Point> z{{0, 0}, {2, 1}, {2, 0}, {0, 1}};
  EXPECT_TRUE(find_polyline_self_intersection(z));
}

TEST(Polyline, SignedDistanceSolidOnTheRight) {
  // Tank listed top-left -> bottom-left -> bottom-right -> top-right: solid outside.
  const std::vector<Point> tank{{0, 1}, {0, 0}, {1, 0}, {1, 1}};
  EXPECT_NEAR(signed_distance_to_polyline({0.5, 0.25}, tank), -0.25, 1e-12);  // inside the tank
  EXPECT_NEAR(signed_distance_to_polyline({0.5, -0.1}, tank), 0.1, 1e-12);    // under the floor
  EXPECT_NEAR(signed_distance_to_polyline({-0.2, 0.5}, tank), 0.2, 1e-12);    // behind the left wall
  // Outside a convex corner of the solid: nearest point is the vertex, side from its pseudo-normal.
  EXPECT_GT(signed_distance_to_polyline({-0.1, -0.1}, tank), 0.0);
  EXPECT_NEAR(signed_distance_to_polyline({-0.1, -0.1}, tank), std::sqrt(0.02), 1e-12);
}

TEST(Polyline, SignedDistanceOnASlope) {
  // A 45-degree slope rising to the right with the solid underneath.
  const std::vector<Point> slope{{0, 0}, {1, 1}};
  EXPECT_LT(signed_distance_to_polyline({0, 1}, slope), 0.0);
  EXPECT_GT(signed_distance_to_polyline({1, 0}, slope), 0.0);
  EXPECT_NEAR(std::abs(signed_distance_to_polyline({1, 0}, slope)), std::sqrt(0.5), 1e-12);
}

TEST(Segment, DistanceAndParameter) {
  double t = -1;
  EXPECT_NEAR(distance_to_segment({0.5, 1}, {0, 0}, {1, 0}, &t), 1.0, 1e-15);
  EXPECT_NEAR(t, 0.5, 1e-15);
  EXPECT_NEAR(distance_to_segment({2, 0}, {0, 0}, {1, 0}, &t), 1.0, 1e-15);
  EXPECT_NEAR(t, 1.0, 1e-15);
}

}  // namespace
}  // namespace landslide::geometry

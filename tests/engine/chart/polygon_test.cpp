// engine/src/chart/polygon.cpp and polygon_decompose.cpp: simplicity, containment and the convex
// decomposition of chart polygons.
#include "usv/polygon.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::polygon {
namespace {

double total_area(const std::vector<std::vector<Point>>& pieces) {
  double sum = 0;
  for (const auto& p : pieces) sum += signed_area(p);
  return sum;
}

void expect_decomposes(const std::vector<Point>& v) {
  const auto pieces = decompose_convex(v);
  ASSERT_FALSE(pieces.empty());
  EXPECT_NEAR(total_area(pieces), signed_area(v), 1e-9 * std::fabs(signed_area(v)));
  for (const auto& p : pieces) {
    EXPECT_TRUE(is_convex(p));
    EXPECT_GT(signed_area(p), 0);
  }
  EXPECT_LE(pieces.size(), v.size() - 2);  // never more than the triangles
}

TEST(ChartPolygon, AreaAndOrientation) {
  const std::vector<Point> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signed_area(square), 4);
  EXPECT_DOUBLE_EQ(signed_area({{0, 0}, {0, 2}, {2, 2}, {2, 0}}), -4);
  EXPECT_TRUE(contains(square, {1, 1}));
  EXPECT_FALSE(contains(square, {3, 1}));
  EXPECT_DOUBLE_EQ(signed_distance(square, {1, 1}), -1);
  EXPECT_DOUBLE_EQ(signed_distance(square, {5, 2}), 3);
}

TEST(ChartPolygon, FindsCrossingEdgesOfABowTie) {
  const auto crossing = find_self_intersection({{0, 0}, {2, 2}, {2, 0}, {0, 2}});
  ASSERT_TRUE(crossing.has_value());
  EXPECT_EQ(crossing->first, 0);
  EXPECT_EQ(crossing->second, 2);
  EXPECT_DOUBLE_EQ(crossing->at.x, 1);
  EXPECT_DOUBLE_EQ(crossing->at.y, 1);
}

TEST(ChartPolygon, FindsTouchingFoldedAndRepeatedVertices) {
  // a vertex touching a non-adjacent edge
  EXPECT_TRUE(find_self_intersection({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}).has_value());
  // an edge folding back over the previous one
  EXPECT_TRUE(find_self_intersection({{0, 0}, {4, 0}, {2, 0}, {2, 3}}).has_value());
  const auto repeated = find_self_intersection({{0, 0}, {4, 0}, {4, 0}, {0, 4}});
  ASSERT_TRUE(repeated.has_value());
  EXPECT_EQ(repeated->first, repeated->second);
  EXPECT_FALSE(find_self_intersection({{0, 0}, {4, 0}, {4, 4}, {0, 4}}).has_value());
}

TEST(ChartPolygon, DecomposesAComb) {
  // a comb of five teeth: reflex vertices at every gap
  std::vector<Point> comb = {{0, 0}, {9, 0}};
  for (int t = 4; t >= 1; --t) {
    comb.push_back({2.0 * t + 1, 5});
    comb.push_back({2.0 * t, 5});
    comb.push_back({2.0 * t, 1});
    comb.push_back({2.0 * t - 1, 1});
  }
  comb.push_back({1, 5});
  comb.push_back({0, 5});
  ASSERT_FALSE(find_self_intersection(comb).has_value());
  ASSERT_GT(signed_area(comb), 0);
  expect_decomposes(comb);
  EXPECT_DOUBLE_EQ(signed_area(comb), 9 + 5 * 4);
  EXPECT_EQ(decompose_convex({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).size(), 1u);  // convex: one piece
}

TEST(ChartPolygon, DecomposesRandomStarPolygons) {
  for (std::uint32_t n = 0; n < 40; ++n) {
    Rng rng(5, n, 0, 0, RngStream::kObstacles);
    const int count = 3 + static_cast<int>(rng.uniform() * 60);
    std::vector<Point> v;
    for (int k = 0; k < count; ++k) {
      const double angle = (k + rng.uniform(-0.3, 0.3)) * 2 * 3.14159265358979 / count;
      const double r = rng.uniform(0.2, 1.0) * 50;
      v.push_back({500 + r * std::cos(angle), 500 + r * std::sin(angle)});
    }
    ASSERT_FALSE(find_self_intersection(v).has_value()) << n;
    expect_decomposes(v);
  }
}

TEST(ChartPolygon, DropsCollinearVertices) {
  // collinear points along the bottom edge give no zero-area piece
  expect_decomposes({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {0, 3}});
}

}  // namespace
}  // namespace usv::polygon

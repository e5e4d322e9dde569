// engine/src/scene/: the static scene of a chart. The grid index returns what brute force finds
// (ranges, contacts, gaps), convex pieces cast exactly (against the same footprint as a box, and
// against the Box2D oracle), and hull contact with a polygon goes through FCL.
#include "scene/static_scene.hpp"

#include "scene/scene_contact.hpp"
#include "scene/scene_lidar.hpp"
#include "sensors/lidar_box2d.hpp"
#include "support/scenes.hpp"

#include "usv/chart_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace usv::detail {
namespace {

ChartObstacle polygon_obstacle(ChartKind kind, std::vector<polygon::Point> vertices,
                               double height) {
  ChartObstacle o;
  o.kind = kind;
  o.vertices = std::move(vertices);
  o.x = polygon::vertex_mean(o.vertices).x, o.y = polygon::vertex_mean(o.vertices).y;
  o.height = height;
  return o;
}

ChartObstacle box_obstacle(ChartKind kind, double x, double y, double length, double width,
                           double yaw, double height) {
  ChartObstacle o;
  o.kind = kind;
  o.x = x, o.y = y, o.length = length, o.width = width, o.yaw = yaw, o.height = height;
  return o;
}

struct Caster {
  LidarModel lidar;
  CollisionShapes collision;
  explicit Caster(const ScenarioSpec& s) {
    lidar = compile_lidar(s.lidar);
    collision = make_collision_shapes(s, 0.037);
  }
  std::vector<Real> cast(const StaticScene& scene, Real x, Real y, Real psi, bool index) const {
    LidarScan scan = make_scan(lidar, static_cast<int>(scene.elements.size()));
    SceneQuery query = make_scene_query(scene);
    cast_lidar(lidar, ObstacleView{nullptr, nullptr, nullptr, nullptr, 0}, x, y, psi, scan);
    cast_scene(lidar, scene, x, y, psi, query, scan, index);
    return std::vector<Real>(scan.ranges.begin(), scan.ranges.end());
  }
};

TEST(StaticScene, GridIndexFindsWhatBruteForceFinds) {
  RandomChartSettings settings;
  settings.density = 4000;
  settings.seed = 5;
  const ChartSpec chart = generate_random_chart(settings);
  const StaticScene scene = compile_scene(chart, 5, 10);
  ASSERT_GT(scene.elements.size(), 3000u);
  const Caster caster(test::open_water());
  SceneQuery query = make_scene_query(scene);
  fcl::CollisionResultd result;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  long returns = 0, contacts = 0;
  for (int pose = 0; pose < 400; ++pose) {
    // near an element, so that the casts and contacts have something to find
    const SceneElement& near = scene.elements[random() % scene.elements.size()];
    const Real x = near.x + static_cast<Real>(16 * unit(random) - 8);
    const Real y = near.y + static_cast<Real>(16 * unit(random) - 8);
    const Real psi = static_cast<Real>(2 * kPi * unit(random) - kPi);
    const auto indexed = caster.cast(scene, x, y, psi, true);
    const auto brute = caster.cast(scene, x, y, psi, false);
    ASSERT_EQ(indexed, brute) << "pose " << pose;  // the same minima, to the bit
    for (const Real r : indexed) returns += r < caster.lidar.max_range;
    const int a = scene_contact(caster.collision, scene, x, y, psi, query, result, true);
    const int b = scene_contact(caster.collision, scene, x, y, psi, query, result, false);
    ASSERT_EQ(a >= 0, b >= 0) << "pose " << pose;
    contacts += a >= 0;
    // the nearest footprint within 12 m
    Real best = 12;
    for (const SceneElement& e : scene.elements) best = std::min(best, element_gap(scene, e, x, y));
    Real drum = 12;
    for (const SceneDrum& d : scene.drums) {
      drum = std::min(drum, static_cast<Real>(std::hypot(x - d.x, y - d.y)) - d.footprint.radius);
    }
    ASSERT_EQ(scene_gap(scene, x, y, 12, query), std::min(best, drum)) << "pose " << pose;
  }
  EXPECT_GT(returns, 400 * 10);  // the casts saw things
  EXPECT_GT(contacts, 4);        // and some poses touch
  // every element is found from beside it, and only once
  for (int i = 0; i < static_cast<int>(scene.elements.size()); ++i) {
    const SceneElement& e = scene.elements[i];
    gather_elements(scene, e.x + e.footprint.bound_radius, e.y, 0.5f, query);
    const auto& found = query.candidates;
    ASSERT_EQ(std::count_if(found.begin(), found.end(),
                            [i](const SceneListing& l) { return l.element == i; }),
              1)
        << "element " << i;
  }
}

// A square island and a pier of the same footprint give the same ranges: the convex piece's
// Cyrus-Beck clipping and the box's slab test agree.
TEST(StaticScene, ConvexPieceCastsLikeTheSameBox) {
  ChartSpec island, pier;
  island.width = island.height = pier.width = pier.height = 1000;
  island.obstacles = {
      polygon_obstacle(ChartKind::kIsland, {{496, 498}, {504, 498}, {504, 502}, {496, 502}}, 0.8)};
  pier.obstacles = {box_obstacle(ChartKind::kPier, 500, 500, 8, 4, 0, 0.8)};
  const StaticScene a = compile_scene(island, 5, 10), b = compile_scene(pier, 5, 10);
  ASSERT_EQ(a.elements.size(), 4u);  // cut at x = 500 and y = 500 into 10 m tiles
  EXPECT_EQ(a.elements[0].shape, SceneShape::kConvex);
  const Caster caster(test::open_water());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0, 1);
  long hits = 0;
  for (int pose = 0; pose < 200; ++pose) {
    const double angle = 2 * kPi * unit(random), distance = 4.5 + 8 * unit(random);
    const Real x = static_cast<Real>(500 + distance * std::cos(angle));
    const Real y = static_cast<Real>(500 + distance * std::sin(angle));
    const Real psi = static_cast<Real>(angle + kPi + 1.2 * unit(random) - 0.6);  // roughly facing
    const auto ra = caster.cast(a, x, y, psi, true), rb = caster.cast(b, x, y, psi, true);
    for (std::size_t i = 0; i < ra.size(); ++i) {
      ASSERT_NEAR(ra[i], rb[i], 2e-4) << "pose " << pose << " beam " << i;
      hits += ra[i] < caster.lidar.max_range;
    }
  }
  EXPECT_GT(hits, 200 * 20);
}

// Islands (star polygons of 7-12 vertices, decomposed into convex pieces), piers and buoys: the
// fast caster against one b2World::RayCast per beam, the pieces as Box2D triangle fans.
TEST(StaticScene, AgreesWithTheBox2DOracleOnPolygons) {
  std::mt19937 random(21);
  std::uniform_real_distribution<double> unit(0, 1);
  const Caster caster(test::open_water());
  long compared = 0, differing = 0, hits = 0;
  for (int layout = 0; layout < 12; ++layout) {
    ChartSpec chart;
    chart.width = chart.height = 1000;
    for (int i = 0; i < 8; ++i) {
      const double cx = 480 + 40 * unit(random), cy = 480 + 40 * unit(random);
      if (i % 3 == 0) {
        const int n = 7 + static_cast<int>(random() % 6);
        std::vector<polygon::Point> v;
        for (int k = 0; k < n; ++k) {
          const double a = 2 * kPi * (k + 0.3 * unit(random)) / n, r = 3 + 4 * unit(random);
          v.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
        }
        chart.obstacles.push_back(polygon_obstacle(ChartKind::kIsland, v, 0.1 + 2 * unit(random)));
      } else if (i % 3 == 1) {
        chart.obstacles.push_back(box_obstacle(ChartKind::kPier, cx, cy, 1 + 6 * unit(random),
                                               0.5 + 2 * unit(random), 2 * kPi * unit(random),
                                               0.05 + 1.5 * unit(random)));
      } else {
        ChartObstacle o;
        o.kind = ChartKind::kMooring;
        o.x = cx, o.y = cy, o.radius = 0.2 + unit(random), o.height = 0.05 + unit(random);
        chart.obstacles.push_back(o);
      }
    }
    const StaticScene scene = compile_scene(chart, 5, 10);
    const Box2dLidar oracle(caster.lidar, {}, &scene);
    for (int pose = 0; pose < 10; ++pose) {
      const Real x = static_cast<Real>(470 + 60 * unit(random));
      const Real y = static_cast<Real>(470 + 60 * unit(random));
      const Real psi = static_cast<Real>(2 * kPi * unit(random) - kPi);
      const auto fast = caster.cast(scene, x, y, psi, true);
      LidarScan reference = make_scan(caster.lidar);
      oracle.cast(x, y, psi, reference);
      for (std::size_t i = 0; i < fast.size(); ++i) {
        ++compared;
        differing += std::fabs(fast[i] - reference.ranges[i]) > 1e-3;
        hits += fast[i] < caster.lidar.max_range;
      }
    }
  }
  EXPECT_GT(hits, compared / 10);
  // beams grazing a vertex or a top's rim flip on float rounding in either caster
  EXPECT_LT(differing, compared / 200) << differing << " of " << compared;
}

TEST(StaticScene, HullTouchesAPolygonThroughFcl) {
  ChartSpec chart;
  chart.width = chart.height = 1000;
  // an L-shaped quay: two convex pieces
  chart.obstacles = {polygon_obstacle(
      ChartKind::kCoastline,
      {{500, 500}, {520, 500}, {520, 505}, {505, 505}, {505, 520}, {500, 520}}, 1.5)};
  const StaticScene scene = compile_scene(chart, 5, 10);
  EXPECT_EQ(scene.elements.size(), 4u);  // two convex arms, each cut into two 10 m tiles
  const Caster caster(test::open_water());
  SceneQuery query = make_scene_query(scene);
  fcl::CollisionResultd result;
  const Real half_length = caster.collision.hull_half_length;
  // heading -x at the quay's inner face (x = 505): the bow 2 cm into it, then 2 cm clear
  const Real pi = static_cast<Real>(kPi);
  EXPECT_GE(scene_contact(caster.collision, scene, 504.98f + half_length, 512, pi, query, result),
            0);
  EXPECT_LT(scene_contact(caster.collision, scene, 505.02f + half_length, 512, pi, query, result),
            0);
  // in the inner corner's water, clear of both arms
  EXPECT_LT(scene_contact(caster.collision, scene, 510, 510, 0.3f, query, result), 0);
  Real gap = 1e9;
  for (const SceneElement& e : scene.elements) gap = std::min(gap, element_gap(scene, e, 510, 510));
  EXPECT_NEAR(gap, 5, 1e-4);
}

}  // namespace
}  // namespace usv::detail

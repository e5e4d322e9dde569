// Tests engine/src/sensors/lidar.cpp: analytic ranges, height gating, the Box2D oracle
// (engine/src/sensors/lidar_box2d.cpp) on random scenes, and per-beam noise statistics.
#include "sensors/lidar.hpp"

#include "collision/shapes.hpp"
#include "sensors/lidar_box2d.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace usv::detail {
namespace {

struct Scene {
  ScenarioSpec spec;
  LidarModel lidar;
  CollisionShapes collision;
  std::vector<ObstacleShape> shapes;
  std::vector<Real> x, y, yaw;
  explicit Scene(ScenarioSpec s) : spec(std::move(s)) {
    lidar = compile_lidar(spec.lidar);
    collision = make_collision_shapes(spec, 0.037);
    for (std::size_t i = 0; i < spec.obstacles.size(); ++i) {
      shapes.push_back(lidar_shape(collision, spec.obstacles[i], static_cast<int>(i)));
      x.push_back(static_cast<Real>(spec.obstacles[i].x));
      y.push_back(static_cast<Real>(spec.obstacles[i].y));
      yaw.push_back(static_cast<Real>(spec.obstacles[i].yaw));
    }
  }
  ObstacleView view() const {
    return ObstacleView{shapes.data(), x.data(), y.data(), yaw.data(),
                        static_cast<int>(shapes.size())};
  }
  // noise-free beam ranges [rings x beams] of the fast caster
  std::vector<Real> cast(Real px, Real py, Real psi) const {
    LidarScan scan = make_scan(lidar);
    cast_lidar(lidar, view(), px, py, psi, scan);
    return std::vector<Real>(scan.ranges.begin(), scan.ranges.end());
  }
  std::vector<Real> features(Real px, Real py, Real psi) const {
    LidarScan scan = make_scan(lidar);
    cast_lidar(lidar, view(), px, py, psi, scan);
    std::vector<Real> f(lidar.num_rings * lidar.sectors);
    pool_sectors(lidar, scan, scan.ranges.data(), f.data());
    return f;
  }
};

int middle_beam(const LidarModel& l) { return l.beams / 2; }  // first beam left of the bow

// Whether a beam passes within 1 mm of a decision boundary of the height rule (tangent to a
// footprint, or descending onto a top at its far rim, or at a footprint's top edge): there the
// answer flips on the last bit of float rounding, in either implementation.
bool near_boundary(const Scene& scene, Real px, Real py, Real psi, int ring, int beam) {
  const LidarModel& l = scene.lidar;
  const Real c = l.beam_cos[beam], s = l.beam_sin[beam];
  for (std::size_t o = 0; o < scene.shapes.size(); ++o) {
    const ObstacleShape& shape = scene.shapes[o];
    const Real wx = scene.x[o] - px, wy = scene.y[o] - py;
    const Real ox = wx * std::cos(psi) + wy * std::sin(psi);
    const Real oy = -wx * std::sin(psi) + wy * std::cos(psi);
    if (shape.kind != ObstacleKind::kReef) {
      const Real across = std::fabs(ox * s - oy * c);
      if (std::fabs(across - shape.radius) < 1e-3) return true;
    }
    Real enter, exit;
    if (!ray_footprint(shape, ox, oy, std::cos(scene.yaw[o] - psi), std::sin(scene.yaw[o] - psi), c,
                       s, enter, exit)) {
      continue;
    }
    const Real slope = l.ring_slope[ring];
    const Real z_enter = l.mount_height + enter * slope;
    const Real top = slope < 0 ? (shape.height - l.mount_height) / slope : Real(1e9);
    if (std::fabs(top - exit) < 1e-3 || std::fabs(z_enter - shape.height) < 1e-4 ||
        std::fabs(enter - l.ring_limit[ring]) < 1e-3 || std::fabs(exit - enter) < 2e-3) {
      return true;
    }
  }
  return false;
}

TEST(Lidar, BuoyAheadAtItsFrontFace) {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::buoy(6.0, 5.0, 0.3, 0.6)};
  const Scene scene(s);
  const auto ranges = scene.cast(1.0, 5.0, 0.0);
  const LidarModel& l = scene.lidar;
  const int b = middle_beam(l);
  // the +1 degree ring: front face at 5 - 0.3 along the ray (beam 0.5 degree off the bow)
  const double angle = l.first_angle + b * l.spacing;
  const double across = 5.0 * std::sin(angle), along = 5.0 * std::cos(angle);
  const double expected = along - std::sqrt(0.09 - across * across);
  EXPECT_NEAR(ranges[b], expected, 1e-4);
  // at 4.7 m the -7 and -15 degree rings have already met the water: no return
  EXPECT_EQ(ranges[l.beams + b], l.max_range);
  EXPECT_EQ(ranges[2 * l.beams + b], l.max_range);
  // behind the lidar: nothing
  const auto behind = scene.cast(1.0, 5.0, Real(kPi));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(behind[k * l.beams + b], l.max_range);
}

TEST(Lidar, DownwardRingsSeeNearObstaclesOrTheirTops) {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::buoy(3.0, 5.0, 0.3, 0.2)};  // 0.2 m high, 2 m ahead
  const Scene scene(s);
  const LidarModel& l = scene.lidar;
  const auto ranges = scene.cast(1.0, 5.0, 0.0);
  const int b = middle_beam(l);
  const double front = ranges[b];
  EXPECT_EQ(front, l.max_range);  // the +1 degree beam passes over it (0.35 m up)
  // -7 degrees: at 1.7 m the beam is at 0.35 - 1.7 tan 7 = 0.141 m < 0.2 m: side hit
  EXPECT_NEAR(ranges[l.beams + b], 1.7, 2e-3);
  // -15 degrees: meets the water at 0.35 / tan 15 = 1.306 m, before reaching it
  EXPECT_EQ(ranges[2 * l.beams + b], l.max_range);
  // a beam that is above the side at the front face but descends onto the top
  ScenarioSpec t = test::open_water();
  t.obstacles = {test::buoy(2.5, 5.0, 0.5, 0.2)};  // front face at 1.0 m, 1 m across
  const Scene top(t);
  const auto r = top.cast(1.0, 5.0, 0.0);
  // front face at ~1.0 m: the -15 degree beam is at 0.35 - 1.0 tan 15 = 0.082 m: side hit
  EXPECT_NEAR(r[2 * l.beams + b], 1.0, 5e-3);
  // -7 degree beam at 1.0 m is at 0.227 m > 0.2: descends onto the top at 0.15 / tan 7
  EXPECT_NEAR(r[l.beams + b], 0.15 / std::tan(7 * kPi / 180), 2e-3);
}

TEST(Lidar, ReefIsSeenByTheDownwardRingsOnlyAndNotByThePlusOneRing) {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::reef(3.3, 5.0, 1.0, 3.0, 0.0, 0.08)};  // front face 1.8 m ahead
  const Scene scene(s);
  const LidarModel& l = scene.lidar;
  for (const double distance : {1.0, 1.5, 2.0, 2.5}) {
    const auto f = scene.features(static_cast<Real>(3.3 - 0.5 - distance), 5.0, 0.0);
    double ring_min[3] = {1e9, 1e9, 1e9};
    for (int k = 0; k < 3; ++k) {
      for (int sct = 0; sct < l.sectors; ++sct)
        ring_min[k] = std::min<double>(ring_min[k], f[k * l.sectors + sct]);
    }
    EXPECT_EQ(ring_min[0], l.max_range) << "the +1 degree ring saw the reef at " << distance;
    EXPECT_LT(std::min(ring_min[1], ring_min[2]), l.max_range)
        << "no downward ring saw the reef at " << distance;
  }
}

TEST(Lidar, PoolingTakesTheSectorMinimum) {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::buoy(6.0, 5.0), test::buoy(1.0, 9.0)};  // ahead, and to port
  const Scene scene(s);
  const LidarModel& l = scene.lidar;
  const auto ranges = scene.cast(1.0, 5.0, 0.0);
  const auto f = scene.features(1.0, 5.0, 0.0);
  for (int k = 0; k < l.num_rings; ++k) {
    for (int sct = 0; sct < l.sectors; ++sct) {
      Real m = l.max_range;
      for (int b = 0; b < l.beams_per_sector; ++b) {
        m = std::min(m, ranges[k * l.beams + sct * l.beams_per_sector + b]);
      }
      EXPECT_EQ(f[k * l.sectors + sct], m);
    }
  }
  EXPECT_NEAR(f[l.sectors / 2], 4.7, 0.01);  // sector just left of the bow
  EXPECT_NEAR(f[l.sectors - 1], 3.7, 0.01);  // the port-most sector sees the second buoy
  EXPECT_EQ(f[0], l.max_range);              // starboard: nothing
}

// Random scenes of buoys, drums and reefs, random lidar poses: every beam of every ring agrees
// with the Box2D reference within 1 mm.
TEST(Lidar, AgreesWithTheBox2DOracleOnRandomScenes) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  long compared = 0, skipped = 0;
  for (const double spacing_deg : {1.0, 0.2}) {
    for (int scene_index = 0; scene_index < 30; ++scene_index) {
      ScenarioSpec s = test::open_water();
      s.lidar.beam_spacing = spacing_deg * kPi / 180;
      for (int i = 0; i < 12; ++i) {
        const double x = 10 * unit(random), y = 10 * unit(random);
        if (i % 4 == 3) {
          s.obstacles.push_back(test::reef(x, y, 0.3 + 2 * unit(random), 0.3 + unit(random),
                                           2 * kPi * unit(random), 0.02 + 0.3 * unit(random)));
        } else {
          s.obstacles.push_back(
              test::buoy(x, y, 0.1 + 0.6 * unit(random), 0.05 + 0.8 * unit(random)));
        }
      }
      const Scene scene(s);
      Box2dLidar oracle(scene.lidar, scene.shapes);
      oracle.set_poses(scene.view());
      for (int pose = 0; pose < 10; ++pose) {
        const Real px = static_cast<Real>(10 * unit(random)),
                   py = static_cast<Real>(10 * unit(random));
        const Real psi = static_cast<Real>(2 * kPi * unit(random) - kPi);
        const auto fast = scene.cast(px, py, psi);
        LidarScan reference = make_scan(scene.lidar);
        oracle.cast(px, py, psi, reference);
        int hits = 0;
        for (std::size_t i = 0; i < fast.size(); ++i) {
          const int ring = static_cast<int>(i) / scene.lidar.beams;
          const int beam = static_cast<int>(i) % scene.lidar.beams;
          ++compared;
          if (near_boundary(scene, px, py, psi, ring, beam)) {
            ++skipped;
            continue;
          }
          ASSERT_NEAR(fast[i], reference.ranges[i], 1e-3)
              << "scene " << scene_index << " pose " << pose << " ring " << i / scene.lidar.beams
              << " beam " << i % scene.lidar.beams;
          hits += fast[i] < scene.lidar.max_range;
        }
        if (pose == 0 && scene_index == 0) {
          EXPECT_GT(hits, 0);
        }
      }
    }
  }
  // boundary beams are a vanishing fraction: the comparison covers the scenes
  EXPECT_LT(skipped, compared / 100) << skipped << " of " << compared;
}

TEST(Lidar, NoiseHasMeanZeroAndTheConfiguredVariance) {
  for (const double variance : {0.05, 0.5, 1.0}) {
    ScenarioSpec s = test::open_water();
    s.lidar.noise_variance = variance;
    s.lidar.max_range = 1000;                            // no clipping at the top
    s.obstacles = {test::buoy(200.0, 5.0, 150.0, 5.0)};  // a wall 50 m ahead across the fan
    const Scene scene(s);
    LidarScan scan = make_scan(scene.lidar);
    std::mt19937 random(3);
    std::normal_distribution<double> normal(0, 1);
    double sum = 0, sum_sq = 0;
    int n = 0;
    for (int repeat = 0; repeat < 200; ++repeat) {
      cast_lidar(scene.lidar, scene.view(), 0.0, 5.0, 0.0, scan);
      add_noise(scene.lidar, scene.lidar.noise_sigma, scan, [&] { return normal(random); });
      for (int b = 0; b < scene.lidar.beams; ++b) {
        if (scan.ranges[b] >= scene.lidar.max_range) continue;
        const double e = scan.noisy[b] - scan.ranges[b];
        sum += e, sum_sq += e * e, ++n;
      }
      clear_scan(scene.lidar, scan);
    }
    ASSERT_GT(n, 10000);
    const double mean = sum / n, var = sum_sq / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 5 * std::sqrt(variance / n)) << variance;
    EXPECT_NEAR(var, variance, 5 * variance * std::sqrt(2.0 / n)) << variance;
    // clear_scan restored every beam
    for (const Real r : scan.ranges) ASSERT_EQ(r, scene.lidar.max_range);
  }
}

}  // namespace
}  // namespace usv::detail

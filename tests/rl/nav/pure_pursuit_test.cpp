// rl/src/nav/pure_pursuit.cpp: the tracker's look-ahead and monotone progress, and the
// pursuit-alone controller driving the real vessel dynamics along a straight and a curved path.
#include "usvrl/nav/pure_pursuit.hpp"

#include "usv/usv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace usv::rl::nav {
namespace {

struct Track {
  double max_cross_track = 0;  // [m] after the first `settle` metres of path
  double final_progress = 0;   // [m]
  bool monotone = true;
};

// Drives the USV100 in calm water with the pursuit-alone controller until the target reaches
// the path's end and the boat is within 2 m of it, or `max_steps` actions.
Track drive(const std::vector<polygon::Point>& path, WorldStart start, double settle,
            int max_steps) {
  const Model model = compile_model(load_vessel_file(USV_DEFAULT_VESSEL), WaterSpec{});
  State state = make_state(1, 1);
  reset_world(model, state, 0, start);
  const PursuitSettings settings;
  PathTracker tracker(path, settings);
  Track track;
  double last_progress = 0, last_target = 0;
  for (int step = 0; step < max_steps; ++step) {
    const double x = state.hull_x[0], y = state.hull_y[0], u = state.hull_u[0];
    const TrackPoint& p = tracker.update(x, y, u);
    track.monotone &= p.progress >= last_progress && p.target_progress >= last_target;
    last_progress = p.progress;
    last_target = p.target_progress;
    if (p.progress > settle) track.max_cross_track = std::max(track.max_cross_track, p.cross_track);
    if (p.at_end && std::hypot(x - path.back().x, y - path.back().y) < 2) break;
    const JetCommand c = pursuit_command(settings, x, y, state.hull_psi[0], u, p.target);
    const Real action[2] = {static_cast<Real>(c.push), static_cast<Real>(c.turn)};
    step_dynamics(model, state, action, 1);
  }
  track.final_progress = tracker.last().progress;
  return track;
}

TEST(NavPursuit, LookAheadGrowsWithSpeedWithinItsClamp) {
  const PursuitSettings s;
  EXPECT_DOUBLE_EQ(look_ahead(s, 0), 3.0);
  EXPECT_DOUBLE_EQ(look_ahead(s, 1.5), 6.0);
  EXPECT_DOUBLE_EQ(look_ahead(s, 10), 12.0);
}

TEST(NavPursuit, TargetsAdvanceAndNeverJumpBack) {
  PathTracker tracker({{0, 0}, {10, 0}, {10, 10}}, PursuitSettings{});
  TrackPoint p = tracker.update(2, 1, 0);
  EXPECT_DOUBLE_EQ(p.progress, 2);
  EXPECT_DOUBLE_EQ(p.cross_track, 1);
  EXPECT_DOUBLE_EQ(p.target.x, 5);
  p = tracker.update(10.5, 4, 0);  // on the second leg: target 3 m further up it
  EXPECT_DOUBLE_EQ(p.progress, 14);
  EXPECT_DOUBLE_EQ(p.target.y, 7);
  p = tracker.update(1, 0, 0);  // the boat drifts back: progress and target stay
  EXPECT_DOUBLE_EQ(p.progress, 14);
  EXPECT_DOUBLE_EQ(p.target.y, 7);
  p = tracker.update(10, 9, 1.5);  // near the end: the target is the last point
  EXPECT_TRUE(p.at_end);
  EXPECT_DOUBLE_EQ(p.target.y, 10);
}

TEST(NavPursuit, IgnoresThePathsFarEndPassingNear) {
  // a U-turn: the last leg passes 2 m from the boat, the first 8 m; only the first is in the
  // 30 m window ahead of the progress
  PathTracker tracker({{0, 0}, {50, 0}, {50, 10}, {0, 10}}, PursuitSettings{});
  const TrackPoint p = tracker.update(5, 8, 0);
  EXPECT_DOUBLE_EQ(p.progress, 5);
  EXPECT_DOUBLE_EQ(p.cross_track, 8);
  EXPECT_FALSE(p.at_end);
}

TEST(NavPursuit, SteersTowardTheTarget) {
  const PursuitSettings s;
  EXPECT_GT(pursuit_command(s, 0, 0, 0, 1, {5, 1}).turn, 0);  // to port: turn > 0
  EXPECT_LT(pursuit_command(s, 0, 0, 0, 1, {5, -1}).turn, 0);
  EXPECT_DOUBLE_EQ(pursuit_command(s, 0, 0, 0, 1, {-5, 0.1}).turn, 1);  // astern: full turn
  EXPECT_DOUBLE_EQ(pursuit_command(s, 0, 0, 0, 1, {5, 0}).turn, 0);
}

TEST(NavPursuit, TracksAStraightPathWithTheRealDynamics) {
  WorldStart start;
  start.x = 0;
  start.y = 4;  // 4 m off the path, heading along it
  const Track t = drive({{0, 0}, {150, 0}}, start, 40, 3000);
  EXPECT_TRUE(t.monotone);
  EXPECT_GT(t.final_progress, 145);
  EXPECT_LT(t.max_cross_track, 0.1);  // converged once 40 m along (measured 0.001 m)
}

TEST(NavPursuit, TracksACurvedPathWithTheRealDynamics) {
  // half a circle of radius 25 m, then a straight leg
  std::vector<polygon::Point> path;
  for (int k = 0; k <= 60; ++k) {
    const double a = -0.5 * kPi + kPi * k / 60;
    path.push_back({25 * std::cos(a), 25 + 25 * std::sin(a)});
  }
  path.push_back({-60, 50});
  WorldStart start;
  start.x = -5;
  start.y = 0;
  const Track t = drive(path, start, 10, 3000);
  EXPECT_TRUE(t.monotone);
  EXPECT_GT(t.final_progress, 0.95 * (25 * kPi + 60));
  EXPECT_LT(t.max_cross_track, 0.8);  // measured 0.40 m: pursuit cuts a curve by about L^2 / 2R
}

}  // namespace
}  // namespace usv::rl::nav

#pragma once
/// @file frame.hpp
/// What one picture of the viewer shows, as plain data: the scene of world 0 of a BatchEnv seen
/// from above (arena, obstacles by kind, goal, the USV and its track), its lidar (every beam of
/// every ring and the pooled features) and the last step (action, reward terms), plus the text
/// of the session. The renderer draws a Frame; capture_frame fills one from an env.

#include "usv/env.hpp"
#include "usv/polygon.hpp"
#include "usv/scenario.hpp"

#include <string>
#include <vector>

namespace usv::viewer {

struct Frame {
  // the scene [m], [rad]; obstacle poses are the env's, kinds and sizes the scenario's
  double arena_width = 15, arena_height = 15;
  std::vector<ObstacleSpec> obstacles;
  double goal_x = 0, goal_y = 0, goal_radius = 1;
  double hull_x = 0, hull_y = 0, hull_psi = 0;  // heading CCW from +x
  double hull_length = 1, hull_beam = 0.45;
  std::vector<float> track_x, track_y;  // the hull before every action of the episode
  // a chart replay (usv view --replay): the arena is a window of the chart around the boat, every
  // position in the frame relative to the window's corner (origin_x, origin_y) [m, whole metres],
  // which the axis labels add back; polygons and boxes as filled outlines; the planned path
  double origin_x = 0, origin_y = 0;
  std::vector<std::vector<polygon::Point>> outlines;
  std::vector<float> path_x, path_y;

  // the lidar at the hull: beam ranges [rings x beams] [m], beam angles from the bow [rad],
  // each ring's reach [m] (where its beams meet the water) and elevation [rad], and the pooled
  // noise-free features [rings x sectors] [m] that the observation scales
  int rings = 0, beams = 0, sectors = 0;
  double max_range = 10;
  std::vector<float> beam_angles, beam_ranges, ring_reach, features;
  std::vector<double> ring_elevations;

  // the last step: the action that was applied, its reward and terms, the episode so far
  float push = 0, turn = 0;
  float step_reward = 0, episode_return = 0;
  float terms[kNumRewardTerms] = {};
  float surge_speed = 0, yaw_rate = 0;        // [m/s], [rad/s]
  float goal_distance = 0, goal_bearing = 0;  // [m], [rad] (> 0 to port)
  int episode = 0, step = 0, max_steps = 0;
  double sim_time = 0;  // [s] of the session

  // text of the session: a title, status lines and the key help at the bottom
  std::string title;
  std::vector<std::string> status;
  std::string help;
};

/// Fills the scene, lidar and step fields of `frame` from world 0 of `env` (the track, the
/// action, the return and the text are the session's). Casts the lidar anew (allocates).
void capture_frame(const BatchEnv& env, Frame& frame);

/// The part of capture_frame that is not the layout: goal, hull, lidar and the last step.
void capture_boat(const BatchEnv& env, Frame& frame);

}  // namespace usv::viewer

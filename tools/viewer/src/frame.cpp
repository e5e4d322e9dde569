// A Frame from world 0 of a BatchEnv (usvviewer/frame.hpp).
#include "usvviewer/frame.hpp"

#include <cmath>

namespace usv::viewer {

void capture_frame(const BatchEnv& env, Frame& frame) {
  // world 0's own layout: a generator draws one per episode
  const BatchEnv::WorldLayout layout = env.layout(0);
  frame.arena_width = layout.arena_width;
  frame.arena_height = layout.arena_height;
  frame.obstacles = layout.obstacles;
  capture_boat(env, frame);
}

void capture_boat(const BatchEnv& env, Frame& frame) {
  const ScenarioSpec& s = env.scenario();
  const State& state = env.state();
  frame.goal_x = env.goal_x()[0];
  frame.goal_y = env.goal_y()[0];
  frame.goal_radius = s.reward.goal_radius;
  frame.hull_x = state.hull_x[0];
  frame.hull_y = state.hull_y[0];
  frame.hull_psi = state.hull_psi[0];
  frame.hull_length = s.vessel.hull.length;
  frame.hull_beam = s.vessel.hull.beam;

  // lidar: every beam, cast anew at the hull's pose, and the pooled features
  frame.rings = static_cast<int>(s.lidar.ring_elevations.size());
  frame.beams = env.num_beams();
  frame.sectors = s.lidar.sectors;
  frame.max_range = s.lidar.max_range;
  frame.ring_elevations = s.lidar.ring_elevations;
  frame.beam_angles = env.beam_angles();
  frame.ring_reach = env.ring_reach();
  frame.beam_ranges.resize(static_cast<std::size_t>(frame.rings) * frame.beams);
  env.cast_beams(0, frame.beam_ranges.data());
  const float* features = env.true_features();
  frame.features.assign(features, features + frame.rings * frame.sectors);

  // the last step
  frame.step_reward = env.rewards()[0];
  for (int t = 0; t < kNumRewardTerms; ++t) frame.terms[t] = env.step_terms()[t];
  frame.surge_speed = static_cast<float>(state.hull_u[0]);
  frame.yaw_rate = static_cast<float>(state.hull_r[0]);
  const double dx = frame.goal_x - frame.hull_x, dy = frame.goal_y - frame.hull_y;
  frame.goal_distance = static_cast<float>(std::hypot(dx, dy));
  frame.goal_bearing =
      static_cast<float>(std::remainder(std::atan2(dy, dx) - frame.hull_psi, 2 * kPi));
  frame.episode = static_cast<int>(state.world_episode[0]);
  frame.step = env.episode_steps()[0];
  frame.max_steps = s.episode.max_steps;
}

}  // namespace usv::viewer

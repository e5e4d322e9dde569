#pragma once
// Episode starts on a chart (scene_episode.cpp): a start anywhere on the water, the goal at a
// drawn distance and bearing from it, both clear of the static scene and the world's slots.

#include "scene/static_scene.hpp"
#include "tasks/resets.hpp"

#include <cstdint>

namespace usv::detail {

/// Start uniform over the chart inside the margin with a uniform heading, keeping clearance +
/// half the hull from every footprint; goal at a distance uniform in [min_goal_distance,
/// max_goal_distance] and a uniform bearing, inside the margin, keeping the clearance. RNG key
/// (seed, world, episode, 0, kGoal); the compile-time fallback after 256 rejected draws.
EpisodeStart draw_scene_start(const ResetRules& rules, const StaticScene& scene,
                              const ObstacleView& slots, const EpisodeStart& fallback,
                              std::uint64_t seed, std::uint32_t world, std::uint32_t episode,
                              SceneQuery& query);

/// A valid pair for an empty slot list, searched deterministically when the env is built;
/// throws InputError naming the scenario when the chart leaves none.
EpisodeStart find_scene_fallback(const ResetRules& rules, const StaticScene& scene);

}  // namespace usv::detail

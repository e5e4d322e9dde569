#pragma once
// The trajectory picture of `usv eval --picture` (the paper's Fig. 16): one top-down panel per
// traced episode with the arena, the obstacles by kind, the start, the goal and the path.

#include "usvrl/eval/evaluate.hpp"

#include "usv/scenario.hpp"

#include <string>
#include <vector>

namespace usv::cli {

/// Writes the picture (.svg or .png, atomically); InputError on a bad path or extension.
void save_trajectory_picture(const ScenarioSpec& scenario,
                             const std::vector<rl::EpisodeTrace>& traces, const std::string& path);

}  // namespace usv::cli

#pragma once
// The lidar against a static scene (scene_lidar.cpp).

#include "scene/static_scene.hpp"
#include "sensors/lidar.hpp"

#include <vector>

namespace usv::detail {

/// Adds the returns of the scene's elements in reach of a lidar at (x, y) with heading psi to a
/// scan already cast against the world's own obstacles (cast_lidar), and merges the windows.
/// `use_index` false casts every element (the brute-force reference).
void cast_scene(const LidarModel& lidar, const StaticScene& scene, Real x, Real y, Real psi,
                SceneQuery& query, LidarScan& scan, bool use_index = true);

/// The same for given candidates [count] (a world's near list, another index's candidates):
/// they must hold every element within the lidar's range.
void cast_elements(const LidarModel& lidar, const StaticScene& scene, Real x, Real y, Real psi,
                   const SceneListing* candidates, int count, LidarScan& scan);

}  // namespace usv::detail

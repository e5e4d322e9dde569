#pragma once
// Hull contact with a static scene (scene_contact.cpp).

#include "collision/shapes.hpp"
#include "scene/static_scene.hpp"

#include <vector>

namespace usv::detail {

/// The first element (grid order) the hull at (x, y, psi) touches, or -1. FCL decides, with
/// libccd as narrowphase; the bounding circles and an exact separating-axis test of the
/// footprints first rule out the pairs that are apart, so FCL (which allocates) runs only at a
/// contact. `use_index` false tests every element (the brute-force reference).
int scene_contact(const CollisionShapes& shapes, const StaticScene& scene, Real x, Real y, Real psi,
                  SceneQuery& query, fcl::CollisionResultd& result, bool use_index = true);

/// The same among given candidates [count] (a world's near list, another index's candidates),
/// which must hold every element the hull could touch.
int contact_elements(const CollisionShapes& shapes, const StaticScene& scene, Real x, Real y,
                     Real psi, const SceneListing* candidates, int count,
                     fcl::CollisionResultd& result);

}  // namespace usv::detail

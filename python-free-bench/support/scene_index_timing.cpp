#include "support/scene_index_timing.hpp"

#include "collision/shapes.hpp"
#include "scene/scene_contact.hpp"
#include "scene/scene_lidar.hpp"

#include "usv/fnv.hpp"
#include "usv/rng.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

namespace usv::bench {
namespace {

struct Pose {
  Real x, y, psi;
};

using Gather =
    std::function<void(Real x, Real y, Real radius, std::vector<detail::SceneListing>& out)>;

// FCL's broadphase as a candidate index: the elements' collision objects in a dynamic AABB
// tree, queried with a box of the query square.
class FclTreeIndex {
 public:
  explicit FclTreeIndex(const detail::StaticScene& scene) : scene_(scene) {
    for (std::size_t i = 0; i < scene.elements.size(); ++i) {
      const detail::SceneElement& e = scene.elements[i];
      auto object = std::make_unique<fcl::CollisionObjectd>(
          scene.geometry[i], detail::fcl_pose(e.x, e.y, scene.center_z[i], e.yaw));
      object->setUserData(reinterpret_cast<void*>(i + 1));  // 0 marks the query
      objects_.push_back(std::move(object));
      manager_.registerObject(objects_.back().get());
    }
    manager_.setup();
  }
  void gather(Real x, Real y, Real radius, std::vector<detail::SceneListing>& out) {
    auto box = std::make_shared<fcl::Boxd>(2 * radius, 2 * radius, 20.0);
    fcl::CollisionObjectd query(box, detail::fcl_pose(x, y, 0, 0));
    query.setUserData(nullptr);  // FCL leaves it uninitialised
    found_.clear();
    manager_.collide(
        &query, &found_, [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
          auto& found = *static_cast<std::vector<int>*>(data);
          const fcl::CollisionObjectd* element = a->getUserData() != nullptr ? a : b;
          found.push_back(static_cast<int>(reinterpret_cast<std::size_t>(element->getUserData())) -
                          1);
          return false;  // keep going
        });
    out.clear();
    for (const int i : found_) out.push_back(scene_.listing[i]);
  }

 private:
  const detail::StaticScene& scene_;
  std::vector<int> found_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  fcl::DynamicAABBTreeCollisionManagerd manager_;
};

IndexTiming time_index(const std::string& name, const detail::StaticScene& scene,
                       const detail::LidarModel& lidar, const detail::CollisionShapes& shapes,
                       const std::vector<Pose>& poses, int repeats, const Gather& gather) {
  IndexTiming t;
  t.index = name;
  detail::LidarScan scan = detail::make_scan(lidar, static_cast<int>(scene.elements.size()));
  std::vector<detail::SceneListing> candidates, contact_candidates;
  candidates.reserve(scene.elements.size());
  contact_candidates.reserve(scene.elements.size());
  fcl::CollisionResultd result;
  std::vector<double> seconds;
  long long gathered = 0;
  for (int r = 0; r < repeats; ++r) {
    std::uint64_t h = kFnvOffset;
    gathered = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const Pose& p : poses) {
      gather(p.x, p.y, lidar.max_range, candidates);
      gathered += static_cast<long long>(candidates.size());
      detail::cast_elements(lidar, scene, p.x, p.y, p.psi, candidates.data(),
                            static_cast<int>(candidates.size()), scan);
      fnv1a_add(h, scan.ranges.data(), scan.ranges.size() * sizeof(Real));
      detail::clear_scan(lidar, scan);
      gather(p.x, p.y, shapes.hull_bound_radius, contact_candidates);
      // which element is found first differs with the index's order: hash whether any is
      const bool touches =
          detail::contact_elements(shapes, scene, p.x, p.y, p.psi, contact_candidates.data(),
                                   static_cast<int>(contact_candidates.size()), result) >= 0;
      fnv1a_add(h, &touches, sizeof touches);
    }
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    t.checksum = h;
  }
  std::sort(seconds.begin(), seconds.end());
  t.query_us = 1e6 * seconds[seconds.size() / 2] / static_cast<double>(poses.size());
  t.mean_candidates = static_cast<double>(gathered) / static_cast<double>(poses.size());
  return t;
}

}  // namespace

std::vector<IndexTiming> measure_scene_indexes(const ChartSpec& chart, const ScenarioSpec& base,
                                               int poses, int repeats, std::uint64_t seed) {
  const detail::LidarModel lidar = detail::compile_lidar(base.lidar);
  const detail::CollisionShapes shapes = detail::make_collision_shapes(base, 0.037);
  std::vector<Pose> drawn;
  Rng rng(seed, 0, 0, 0, RngStream::kGoal);
  for (int i = 0; i < poses; ++i) {
    const Real x = static_cast<Real>(rng.uniform(0, chart.width));
    const Real y = static_cast<Real>(rng.uniform(0, chart.height));
    drawn.push_back(Pose{x, y, static_cast<Real>(rng.uniform(-kPi, kPi))});
  }
  std::vector<IndexTiming> out;
  {
    const detail::StaticScene scene = detail::compile_scene(chart, 5, lidar.max_range);
    detail::SceneQuery query = detail::make_scene_query(scene);
    out.push_back(
        time_index("brute force", scene, lidar, shapes, drawn, repeats,
                   [&](Real x, Real y, Real radius, std::vector<detail::SceneListing>& found) {
                     detail::gather_elements(scene, x, y, radius, query, false);
                     found = query.candidates;
                   }));
    FclTreeIndex tree(scene);
    out.push_back(
        time_index("FCL dynamic AABB tree", scene, lidar, shapes, drawn, repeats,
                   [&](Real x, Real y, Real radius, std::vector<detail::SceneListing>& found) {
                     tree.gather(x, y, radius, found);
                   }));
  }
  for (const Real cell : {Real(2.5), Real(5), Real(10), Real(20), Real(40)}) {
    const detail::StaticScene scene = detail::compile_scene(chart, cell, lidar.max_range);
    detail::SceneQuery query = detail::make_scene_query(scene);
    char name[32];
    std::snprintf(name, sizeof name, "grid %g m", static_cast<double>(cell));
    out.push_back(
        time_index(name, scene, lidar, shapes, drawn, repeats,
                   [&](Real x, Real y, Real radius, std::vector<detail::SceneListing>& found) {
                     detail::gather_elements(scene, x, y, radius, query);
                     found = query.candidates;
                   }));
  }
  return out;
}

}  // namespace usv::bench

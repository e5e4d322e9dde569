#include "scene/scene_contact.hpp"

#include <cmath>

namespace usv::detail {
namespace {

// Separating axes of the hull rectangle and a convex piece: the hull's two axes and the piece's
// edge normals; apart by more than 1 mm on one of them means no contact (touching cases still
// go to FCL, as in collision/shapes.cpp).
bool piece_apart(const CollisionShapes& shapes, const StaticScene& scene, const SceneElement& e,
                 Real x, Real y, Real psi) {
  constexpr Real kMargin = Real(1e-3);
  const Real c = std::cos(psi), s = std::sin(psi);
  const Real hx = shapes.hull_half_length, hy = shapes.hull_half_width;
  const int first = e.first_edge, last = e.first_edge + e.num_edges;
  // the piece's edges: the hull's support point along each outward normal
  for (int k = first; k < last; ++k) {
    const Real nx = scene.edge_nx[k], ny = scene.edge_ny[k];
    const Real reach = hx * std::fabs(nx * c + ny * s) + hy * std::fabs(-nx * s + ny * c);
    if (nx * x + ny * y - reach > scene.edge_c[k] + kMargin) return true;
  }
  // the hull's axes: the piece's vertices projected
  const Real axes[2][3] = {{c, s, hx}, {-s, c, hy}};
  for (const auto& axis : axes) {
    const Real centre = axis[0] * x + axis[1] * y;
    Real lo = Real(1e30), hi = Real(-1e30);
    for (int k = first; k < last; ++k) {
      const Real p = axis[0] * scene.vertex_x[k] + axis[1] * scene.vertex_y[k];
      lo = p < lo ? p : lo;
      hi = p > hi ? p : hi;
    }
    if (lo > centre + axis[2] + kMargin || hi < centre - axis[2] - kMargin) return true;
  }
  return false;
}

}  // namespace

int scene_contact(const CollisionShapes& shapes, const StaticScene& scene, Real x, Real y, Real psi,
                  SceneQuery& query, fcl::CollisionResultd& result, bool use_index) {
  gather_elements(scene, x, y, shapes.hull_bound_radius, query, use_index);
  return contact_elements(shapes, scene, x, y, psi, query.candidates.data(),
                          static_cast<int>(query.candidates.size()), result);
}

int contact_elements(const CollisionShapes& shapes, const StaticScene& scene, Real x, Real y,
                     Real psi, const SceneListing* candidates, int count,
                     fcl::CollisionResultd& result) {
  for (const SceneListing* it = candidates; it != candidates + count; ++it) {
    const SceneListing& l = *it;
    const Real dx = l.x - x, dy = l.y - y;
    const Real reach = shapes.hull_bound_radius + l.bound;
    if (dx * dx + dy * dy > reach * reach) continue;
    const int i = l.element;
    const SceneElement& e = scene.elements[i];
    if (e.shape != SceneShape::kConvex) {
      if (hull_contact(shapes, e.footprint, *scene.geometry[i], scene.center_z[i], x, y, psi, e.x,
                       e.y, e.yaw, result)) {
        return i;
      }
      continue;
    }
    if (piece_apart(shapes, scene, e, x, y, psi)) continue;
    fcl::CollisionRequestd request;
    request.gjk_solver_type = fcl::GJKSolverType::GST_LIBCCD;
    request.num_max_contacts = 1;
    result.clear();
    fcl::collide(shapes.hull.get(), fcl_pose(x, y, shapes.hull_center_z, psi),
                 scene.geometry[i].get(), fcl_pose(e.x, e.y, scene.center_z[i], 0.0), request,
                 result);
    if (result.isCollision()) return i;
  }
  return -1;
}

}  // namespace usv::detail

#include "scene/static_scene.hpp"

#include "scene/tile_clip.hpp"

#include "usv/polygon.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv::detail {
namespace {

// [m] side of the tiles convex pieces are cut into: the grid's cell, so that a piece is listed
// in one to four cells and a boat meets only the coast near it
constexpr double kPieceTile = 10;

// The piece extruded from kObstacleDepth below the water to `height`, centred on z = 0 in its
// own frame; faces are outward and counter-clockwise seen from outside, as fcl::Convex wants.
std::shared_ptr<fcl::CollisionGeometryd> prism(const std::vector<polygon::Point>& piece, double cx,
                                               double cy, double half_z) {
  const int n = static_cast<int>(piece.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const double z : {-half_z, half_z}) {
    for (const polygon::Point& p : piece) vertices->emplace_back(p.x - cx, p.y - cy, z);
  }
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // bottom, seen from below: clockwise from above
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);  // top
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

ItemBox box_of(const SceneElement& e) {
  const Real r = e.footprint.bound_radius;
  return ItemBox{e.x - r, e.y - r, e.x + r, e.y + r};
}

// One convex piece: its edges, its bounding circle (about the vertex box's centre) and its prism.
void add_piece(const ChartObstacle& o, int index, const std::vector<polygon::Point>& piece,
               StaticScene& s) {
  SceneElement e{};
  e.shape = SceneShape::kConvex;
  e.chart_index = index;
  e.chart_kind = o.kind;
  e.charted = o.charted;
  double x0 = piece[0].x, x1 = x0, y0 = piece[0].y, y1 = y0;
  for (const polygon::Point& p : piece) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  double bound = 0;
  for (const polygon::Point& p : piece) bound = std::max(bound, std::hypot(p.x - cx, p.y - cy));
  e.x = static_cast<Real>(cx), e.y = static_cast<Real>(cy), e.yaw = 0;
  e.footprint.kind = ObstacleKind::kReef;
  e.footprint.height = static_cast<Real>(o.height);
  e.footprint.bound_radius = static_cast<Real>(bound + 1e-3);  // float rounding of the vertices
  e.first_edge = static_cast<int>(s.edge_c.size());
  e.num_edges = static_cast<int>(piece.size());
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const polygon::Point a = piece[i], b = piece[(i + 1) % piece.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const double nx = (b.y - a.y) / length, ny = -(b.x - a.x) / length;  // right of a CCW edge
    s.edge_nx.push_back(static_cast<Real>(nx));
    s.edge_ny.push_back(static_cast<Real>(ny));
    s.edge_c.push_back(static_cast<Real>(nx * a.x + ny * a.y));
    s.vertex_x.push_back(static_cast<Real>(a.x));
    s.vertex_y.push_back(static_cast<Real>(a.y));
  }
  const double vertical = o.height + kObstacleDepth;
  s.geometry.push_back(prism(piece, cx, cy, 0.5 * vertical));
  s.center_z.push_back(0.5 * (o.height - kObstacleDepth));
  s.elements.push_back(e);
}

}  // namespace

StaticScene compile_scene(const ChartSpec& chart, Real cell, Real query_radius) {
  StaticScene s;
  s.width = chart.width;
  s.height = chart.height;
  for (int index = 0; index < static_cast<int>(chart.obstacles.size()); ++index) {
    const ChartObstacle& o = chart.obstacles[index];
    const double vertical = o.height + kObstacleDepth;
    switch (chart_shape(o.kind)) {
      case ChartShape::kPolygon:
        for (const auto& piece : polygon::decompose_convex(o.vertices)) {
          for (const auto& part : clip_to_tiles(piece, kPieceTile)) add_piece(o, index, part, s);
        }
        break;
      case ChartShape::kBox: {
        SceneElement e{};
        e.shape = SceneShape::kBox;
        e.footprint.kind = ObstacleKind::kReef;
        e.footprint.half_length = static_cast<Real>(0.5 * o.length);
        e.footprint.half_width = static_cast<Real>(0.5 * o.width);
        e.footprint.height = static_cast<Real>(o.height);
        e.footprint.bound_radius = static_cast<Real>(0.5 * std::hypot(o.length, o.width));
        e.x = static_cast<Real>(o.x), e.y = static_cast<Real>(o.y),
        e.yaw = static_cast<Real>(o.yaw);
        e.chart_index = index, e.chart_kind = o.kind, e.charted = o.charted;
        s.geometry.push_back(std::make_shared<fcl::Boxd>(o.length, o.width, vertical));
        s.center_z.push_back(0.5 * (o.height - kObstacleDepth));
        s.elements.push_back(e);
        break;
      }
      case ChartShape::kCylinder: {
        ObstacleShape f{};
        f.kind = o.kind == ChartKind::kDrum ? ObstacleKind::kDrum : ObstacleKind::kBuoy;
        f.radius = static_cast<Real>(o.radius);
        f.height = static_cast<Real>(o.height);
        f.bound_radius = f.radius;
        if (o.kind == ChartKind::kDrum) {
          s.drums.push_back(
              SceneDrum{f, static_cast<Real>(o.x), static_cast<Real>(o.y), index, o.charted});
          break;
        }
        SceneElement e{};
        e.shape = SceneShape::kCylinder;
        e.footprint = f;
        e.x = static_cast<Real>(o.x), e.y = static_cast<Real>(o.y), e.yaw = 0;
        e.chart_index = index, e.chart_kind = o.kind, e.charted = o.charted;
        s.geometry.push_back(std::make_shared<fcl::Cylinderd>(o.radius, vertical));
        s.center_z.push_back(0.5 * (o.height - kObstacleDepth));
        s.elements.push_back(e);
        break;
      }
    }
  }
  std::vector<ItemBox> boxes;
  for (const SceneElement& e : s.elements) boxes.push_back(box_of(e));
  const auto listing_of = [&s](int i, bool spans) {
    const SceneElement& e = s.elements[i];
    return SceneListing{e.x, e.y, e.footprint.bound_radius, e.footprint.height, i, e.shape, spans};
  };
  s.grid = UniformGrid<SceneListing>(boxes, chart.width, chart.height, cell, listing_of);
  // the brute-force reference lists every element once: none spans anything
  for (int i = 0; i < static_cast<int>(s.elements.size()); ++i) {
    s.listing.push_back(listing_of(i, false));
  }
  std::vector<ItemBox> drum_boxes;
  for (const SceneDrum& d : s.drums) {
    const Real r = d.footprint.bound_radius;
    drum_boxes.push_back(ItemBox{d.x - r, d.y - r, d.x + r, d.y + r});
  }
  s.drum_grid =
      UniformGrid<int>(drum_boxes, chart.width, chart.height, cell, [](int i, bool) { return i; });
  s.drum_words = static_cast<int>((s.drums.size() + 63) / 64);
  s.max_candidates =
      std::min(static_cast<int>(s.elements.size()), s.grid.max_listings(query_radius + Real(1)));
  return s;
}

SceneQuery make_scene_query(const StaticScene& scene) {
  SceneQuery q;
  q.candidates.reserve(scene.elements.size());
  q.stamp.assign(scene.elements.size(), 0);
  return q;
}

void gather_elements(const StaticScene& scene, Real x, Real y, Real radius, SceneQuery& query,
                     bool use_index) {
  query.candidates.clear();
  if (!use_index) {
    query.candidates.insert(query.candidates.end(), scene.listing.begin(), scene.listing.end());
    return;
  }
  gather_rectangle(scene, x - radius, y - radius, x + radius, y + radius, query);
}

void gather_rectangle(const StaticScene& scene, Real x0, Real y0, Real x1, Real y1,
                      SceneQuery& query) {
  query.candidates.clear();
  if (++query.generation == 0) {  // wrapped: forget every stamp
    std::fill(query.stamp.begin(), query.stamp.end(), 0u);
    query.generation = 1;
  }
  const std::uint32_t g = query.generation;
  scene.grid.visit(x0, y0, x1, y1, [&](const SceneListing& l) {
    if (l.x + l.bound < x0 || l.x - l.bound > x1 || l.y + l.bound < y0 || l.y - l.bound > y1) {
      return;
    }
    if (l.spans) {
      if (query.stamp[l.element] == g) return;
      query.stamp[l.element] = g;
    }
    query.candidates.push_back(l);
  });
}

Real element_gap(const StaticScene& scene, const SceneElement& e, Real x, Real y) {
  if (e.shape != SceneShape::kConvex) return footprint_gap(e.footprint, e.x, e.y, e.yaw, x, y);
  // inside: the depth below the nearest edge's line (exact for a convex piece); outside: the
  // distance to the nearest edge segment
  Real depth = -std::numeric_limits<Real>::max();
  for (int k = e.first_edge; k < e.first_edge + e.num_edges; ++k) {
    depth = std::max(depth, scene.edge_nx[k] * x + scene.edge_ny[k] * y - scene.edge_c[k]);
  }
  if (depth <= 0) return depth;
  Real best = std::numeric_limits<Real>::max();
  for (int k = e.first_edge; k < e.first_edge + e.num_edges; ++k) {
    const int next = k + 1 < e.first_edge + e.num_edges ? k + 1 : e.first_edge;
    const double ax = scene.vertex_x[k], ay = scene.vertex_y[k];
    const double ex = scene.vertex_x[next] - ax, ey = scene.vertex_y[next] - ay;
    const double t = std::clamp(((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, static_cast<Real>(std::hypot(x - ax - t * ex, y - ay - t * ey)));
  }
  return best;
}

Real scene_gap(const StaticScene& scene, Real x, Real y, Real reach, SceneQuery& query,
               int* nearest) {
  Real best = reach;
  if (nearest != nullptr) *nearest = -1;
  gather_elements(scene, x, y, reach, query);
  for (const SceneListing& l : query.candidates) {
    const Real gap = element_gap(scene, scene.elements[l.element], x, y);
    if (gap < best) {
      best = gap;
      if (nearest != nullptr) *nearest = l.element;
    }
  }
  // a drum listed in several cells gives the same gap each time: no stamps needed
  scene.drum_grid.visit(x - reach, y - reach, x + reach, y + reach, [&](int i) {
    const SceneDrum& d = scene.drums[i];
    best = std::min(best, static_cast<Real>(std::hypot(x - d.x, y - d.y)) - d.footprint.radius);
  });
  return best;
}

}  // namespace usv::detail

#pragma once
// A chart's obstacles as one static scene that every world shares (Sec. 4.3's kilometre maps):
// cylinders, boxes and the convex pieces of polygons, each with its FCL geometry, behind a
// uniform grid, so the lidar, the hull contact, the resets and the drums' waking visit what is
// near a boat and not the whole map (docs/environment.md#chart-scenes).

#include "collision/shapes.hpp"
#include "geometry/shapes.hpp"
#include "scene/uniform_grid.hpp"

#include "usv/chart.hpp"
#include "usv/state.hpp"

#include <fcl/narrowphase/collision.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace usv::detail {

enum class SceneShape : std::uint8_t { kCylinder, kBox, kConvex };

/// One element: a whole cylinder or box, or one convex piece of a polygon.
struct SceneElement {
  SceneShape shape;
  /// The lidar's and the resets' view: kind kReef for boxes, kBuoy for cylinders (a footprint
  /// kind, not the chart's), sizes, height and the bounding circle; convex pieces use height
  /// and bound_radius only.
  ObstacleShape footprint;
  Real x, y, yaw;          // [m] centre (convex pieces: their bounding circle's), [rad] boxes
  int first_edge = 0;      // convex pieces: edges [first_edge, first_edge + num_edges)
  int num_edges = 0;       //   of StaticScene's edge arrays, counter-clockwise
  int chart_index = -1;    // in ChartSpec::obstacles
  ChartKind chart_kind{};  // of that obstacle
  bool charted = true;
};

/// What a query reads of an element before touching it (the grid's cells hold these): its
/// bounding circle, height and shape.
struct SceneListing {
  Real x, y;             // [m] centre of the bounding circle
  Real bound;            // [m] its radius
  Real height;           // [m] top above the water
  std::int32_t element;  // index into StaticScene::elements
  SceneShape shape;      //
  bool spans;            // listed in several cells: a query may meet it twice
};

/// A drum of the chart: it sleeps at its charted place until a boat comes within the wake
/// radius, then drifts in that world's own obstacle slots (env/scene_drums.cpp).
struct SceneDrum {
  ObstacleShape footprint;  // kind kDrum
  Real x, y;                // [m] where the chart puts it
  int chart_index = -1;
  bool charted = false;
};

struct StaticScene {
  std::vector<SceneElement> elements;
  // edges of the convex pieces in the world frame: q is inside the piece when
  // edge_nx q_x + edge_ny q_y <= edge_c for all its edges (outward unit normals)
  AlignedVector<Real> edge_nx, edge_ny, edge_c;  // (edges) [-], [-], [m]
  AlignedVector<Real> vertex_x, vertex_y;        // (edges) [m] edge i starts at vertex i
  // FCL: a cylinder, box or convex prism per element, centred center_z [m] above the water
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;  // (elements)
  std::vector<double> center_z;                                    // (elements)
  std::vector<SceneListing> listing;  // (elements) each element once, for brute force
  UniformGrid<SceneListing> grid;     // elements by their bounding circles' boxes

  std::vector<SceneDrum> drums;
  UniformGrid<int> drum_grid;  // drums by their bounding boxes
  int drum_words = 0;          // 64-bit words of a world's awake-drum bitset

  double width = 0, height = 0;  // [m] the chart's area
  int max_candidates = 0;        // most elements a lidar query can return (scratch capacity)
};

/// Compiles a chart: polygons decomposed into convex pieces (usv/polygon.hpp), each obstacle
/// given the FCL shape of its footprint extruded from kObstacleDepth below the water to its
/// height, the grid's cells `cell` [m] on a side. `query_radius` [m] is the lidar's reach, for
/// the scratch capacity.
StaticScene compile_scene(const ChartSpec& chart, Real cell, Real query_radius);

/// Per-thread scratch of scene queries: the candidate list and the stamps that keep an element
/// spanning several cells from being visited twice.
struct SceneQuery {
  std::vector<SceneListing> candidates;
  std::vector<std::uint32_t> stamp;  // (elements) generation of the last visit
  std::uint32_t generation = 0;
};
SceneQuery make_scene_query(const StaticScene& scene);

/// The elements whose bounding boxes meet the square of half-side `radius` [m] about (x, y),
/// each once, in grid order; into query.candidates (no allocation once it has grown).
/// `use_index` false visits every element instead (the brute-force reference of tests and
/// benchmarks).
void gather_elements(const StaticScene& scene, Real x, Real y, Real radius, SceneQuery& query,
                     bool use_index = true);

/// The same for the rectangle [x0, x1] x [y0, y1] [m].
void gather_rectangle(const StaticScene& scene, Real x0, Real y0, Real x1, Real y1,
                      SceneQuery& query);

/// Horizontal gap [m] from (x, y) to element e's footprint, negative inside.
Real element_gap(const StaticScene& scene, const SceneElement& e, Real x, Real y);

/// The smallest element_gap over the elements and sleeping drums within `reach` [m] of (x, y),
/// or `reach` when none is nearer (resets' clearance); the element's index into `nearest`
/// (-1 when none), drums not counted.
Real scene_gap(const StaticScene& scene, Real x, Real y, Real reach, SceneQuery& query,
               int* nearest = nullptr);

}  // namespace usv::detail

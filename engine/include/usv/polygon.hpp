#pragma once
/// @file polygon.hpp
/// Simple polygons of charts (usv/chart.hpp): area, simplicity, containment, distance, and the
/// decomposition into convex pieces that FCL collision and exact ray casting need (a convex
/// piece is one FCL convex shape and one slab test per ray).

#include <optional>
#include <vector>

namespace usv::polygon {

struct Point {
  double x = 0, y = 0;  // [m] world frame
};

/// (a - o) x (b - o) [m^2]: positive when o, a, b turn counter-clockwise, zero when collinear.
inline double cross(Point o, Point a, Point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Shoelace area [m^2]: positive when the vertices run counter-clockwise.
double signed_area(const std::vector<Point>& vertices);

/// The mean of the vertices (a label point; not the area centroid).
Point vertex_mean(const std::vector<Point>& vertices);

/// Two edges of a polygon that cross or touch; edge k runs from vertex k to vertex k + 1.
struct EdgeCrossing {
  int first = 0, second = 0;  // edge indices, first < second
  Point at;                   // [m] a point they share
};

/// The first pair of edges that makes the polygon non-simple: non-adjacent edges that cross or
/// touch, adjacent edges that fold back over each other, or a zero-length edge (first ==
/// second). Edges are swept in order of their smallest x, so a coastline of n vertices costs
/// about n log n, not n^2. Nothing when the polygon is simple.
std::optional<EdgeCrossing> find_self_intersection(const std::vector<Point>& vertices);

/// Whether `p` is inside (even-odd rule; points on the boundary may go either way).
bool contains(const std::vector<Point>& vertices, Point p);

/// Distance [m] from `p` to the polygon's boundary, negative inside.
double signed_distance(const std::vector<Point>& vertices, Point p);

/// Whether every turn of the closed vertex list is to the left or straight (counter-clockwise
/// convex, collinear vertices allowed).
bool is_convex(const std::vector<Point>& vertices);

/// Convex pieces of a simple counter-clockwise polygon (find_self_intersection empty, positive
/// area): ear-clipping triangulation, then Hertel-Mehlhorn merging of triangles across each
/// diagonal whose removal keeps both sides convex, which gives at most four times the minimum
/// number of pieces (Hertel & Mehlhorn 1983). Each piece is counter-clockwise; their areas sum
/// to the polygon's. Degenerate (collinear) vertices give no piece of zero area.
std::vector<std::vector<Point>> decompose_convex(const std::vector<Point>& vertices);

}  // namespace usv::polygon

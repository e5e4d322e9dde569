// Convex decomposition of simple polygons (usv/polygon.hpp): ear clipping, then Hertel-Mehlhorn.
#include "usv/polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace usv::polygon {
namespace {

// p in the closed triangle abc (counter-clockwise).
bool in_triangle(Point a, Point b, Point c, Point p) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

using Triangle = std::array<int, 3>;

// Ear clipping over a doubly linked ring of vertex indices. An ear is a convex vertex whose
// triangle holds no reflex vertex of the ring (only reflex vertices can lie inside a convex
// vertex's triangle), so the test scans the reflex ones. Collinear vertices are dropped
// without a triangle.
std::vector<Triangle> triangulate(const std::vector<Point>& v) {
  const int n = static_cast<int>(v.size());
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  const auto turn = [&](int i) { return cross(v[prev[i]], v[i], v[next[i]]); };
  std::vector<Triangle> triangles;
  int remaining = n, i = 0, since_last_ear = 0;
  while (remaining > 3 && since_last_ear <= remaining) {
    const int a = prev[i], c = next[i];
    bool ear = false, degenerate = false;
    const double t = turn(i);
    if (t == 0) {
      degenerate = true;
    } else if (t > 0) {
      ear = true;
      for (int k = next[c]; k != a; k = next[k]) {
        const Point p = v[k];
        if (turn(k) <= 0 && in_triangle(v[a], v[i], v[c], p) && !(p.x == v[a].x && p.y == v[a].y) &&
            !(p.x == v[c].x && p.y == v[c].y)) {
          ear = false;
          break;
        }
      }
    }
    if (ear || degenerate) {
      if (ear) triangles.push_back({a, i, c});
      next[a] = c;
      prev[c] = a;
      --remaining;
      since_last_ear = 0;
      i = a;  // the neighbours' turns changed: test them again first
    } else {
      i = c;
      ++since_last_ear;
    }
  }
  if (remaining == 3 && turn(i) != 0) triangles.push_back({prev[i], i, next[i]});
  return triangles;
}

// Joins convex pieces p (holding edge a -> b) and q (holding b -> a) across that edge.
std::vector<int> join(const std::vector<int>& p, const std::vector<int>& q, int a, int b) {
  const auto rotate_to = [](std::vector<int> ring, int first) {
    std::rotate(ring.begin(), std::find(ring.begin(), ring.end(), first), ring.end());
    return ring;
  };
  std::vector<int> joined = rotate_to(p, b);      // b ... a
  const std::vector<int> rest = rotate_to(q, a);  // a ... b
  joined.insert(joined.end(), rest.begin() + 1, rest.end() - 1);
  return joined;
}

bool has_edge(const std::vector<int>& ring, int a, int b) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (ring[k] == a && ring[(k + 1) % ring.size()] == b) return true;
  }
  return false;
}

std::vector<Point> points_of(const std::vector<Point>& v, const std::vector<int>& ring) {
  std::vector<Point> out;
  out.reserve(ring.size());
  for (int k : ring) out.push_back(v[k]);
  return out;
}

}  // namespace

std::vector<std::vector<Point>> decompose_convex(const std::vector<Point>& v) {
  const std::vector<Triangle> triangles = triangulate(v);
  std::vector<std::vector<int>> pieces;
  for (const Triangle& t : triangles) pieces.push_back({t[0], t[1], t[2]});
  // the two pieces beside each diagonal (an edge two triangles share)
  std::map<std::pair<int, int>, std::vector<int>> sides;
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
    for (int k = 0; k < 3; ++k) {
      const int a = pieces[p][k], b = pieces[p][(k + 1) % 3];
      sides[{std::min(a, b), std::max(a, b)}].push_back(p);
    }
  }
  // Hertel-Mehlhorn: remove each diagonal whose two sides join into a convex piece
  std::vector<int> owner(pieces.size());
  std::iota(owner.begin(), owner.end(), 0);
  const auto root = [&](int p) {
    while (owner[p] != p) p = owner[p] = owner[owner[p]];
    return p;
  };
  for (const auto& [edge, beside] : sides) {
    if (beside.size() != 2) continue;  // a polygon edge
    const int p = root(beside[0]), q = root(beside[1]);
    if (p == q) continue;
    int a = edge.first, b = edge.second;
    if (!has_edge(pieces[p], a, b)) std::swap(a, b);
    std::vector<int> joined = join(pieces[p], pieces[q], a, b);
    if (!is_convex(points_of(v, joined))) continue;
    pieces[p] = std::move(joined);
    pieces[q].clear();
    owner[q] = p;
  }
  std::vector<std::vector<Point>> convex;
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
    if (owner[p] == p) convex.push_back(points_of(v, pieces[p]));
  }
  return convex;
}

}  // namespace usv::polygon

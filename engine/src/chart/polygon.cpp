// Simple-polygon predicates of charts (usv/polygon.hpp). Orientation tests are plain double
// cross products: chart vertices are metres with at most millimetre detail, far from the
// rounding that would need exact predicates.
#include "usv/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace usv::polygon {
namespace {

int sign(double v) { return (v > 0) - (v < 0); }

// Whether q, collinear with segment ab, lies within its bounding box.
bool on_segment(Point a, Point b, Point q) {
  return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
         q.y <= std::max(a.y, b.y);
}

// Closed segments ab and cd share a point (the classic four-orientation test).
bool segments_meet(Point a, Point b, Point c, Point d) {
  const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

// A point both segments contain, for the message: their line intersection, or an endpoint
// when they are collinear.
Point meeting_point(Point a, Point b, Point c, Point d) {
  const double denominator = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
  if (denominator != 0) {
    const double t = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / denominator;
    return Point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  }
  for (Point p : {a, b}) {
    if (on_segment(c, d, p)) return p;
  }
  return c;
}

double segment_distance(Point a, Point b, Point p) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double length_sq = ex * ex + ey * ey;
  double t = length_sq > 0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / length_sq : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey));
}

}  // namespace

double signed_area(const std::vector<Point>& v) {
  double twice = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Point a = v[i], b = v[(i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

Point vertex_mean(const std::vector<Point>& v) {
  Point sum;
  for (const Point& p : v) {
    sum.x += p.x;
    sum.y += p.y;
  }
  return Point{sum.x / v.size(), sum.y / v.size()};
}

std::optional<EdgeCrossing> find_self_intersection(const std::vector<Point>& v) {
  const int n = static_cast<int>(v.size());
  const auto start = [&](int e) { return v[e]; };
  const auto end = [&](int e) { return v[(e + 1) % n]; };
  for (int e = 0; e < n; ++e) {
    if (start(e).x == end(e).x && start(e).y == end(e).y) return EdgeCrossing{e, e, start(e)};
  }
  // adjacent edges share their vertex; they break simplicity only by folding back
  for (int e = 0; e < n; ++e) {
    const int f = (e + 1) % n;
    const Point a = start(e), b = end(e), c = end(f);
    if (cross(a, b, c) == 0 && (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0) {
      return EdgeCrossing{std::min(e, f), std::max(e, f), on_segment(a, b, c) ? c : a};
    }
  }
  // sweep: edges by their smallest x, each tested against those whose x-range overlaps it
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const auto min_x = [&](int e) { return std::min(start(e).x, end(e).x); };
  const auto max_x = [&](int e) { return std::max(start(e).x, end(e).x); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return min_x(a) < min_x(b); });
  std::optional<EdgeCrossing> found;
  for (int k = 0; k < n; ++k) {
    const int e = order[k];
    const double lo_y = std::min(start(e).y, end(e).y), hi_y = std::max(start(e).y, end(e).y);
    for (int m = k + 1; m < n && min_x(order[m]) <= max_x(e); ++m) {
      const int f = order[m];
      if (std::abs(e - f) == 1 || std::abs(e - f) == n - 1) continue;
      if (std::max(start(f).y, end(f).y) < lo_y || std::min(start(f).y, end(f).y) > hi_y) continue;
      if (!segments_meet(start(e), end(e), start(f), end(f))) continue;
      // the lowest pair, so that the message does not depend on the sweep order
      const EdgeCrossing c{std::min(e, f), std::max(e, f),
                           meeting_point(start(e), end(e), start(f), end(f))};
      if (!found || c.first < found->first ||
          (c.first == found->first && c.second < found->second)) {
        found = c;
      }
    }
  }
  return found;
}

bool contains(const std::vector<Point>& v, Point p) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x) {
      inside = !inside;
    }
  }
  return inside;
}

double signed_distance(const std::vector<Point>& v, Point p) {
  double nearest = INFINITY;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    nearest = std::min(nearest, segment_distance(v[i], v[(i + 1) % n], p));
  }
  return contains(v, p) ? -nearest : nearest;
}

bool is_convex(const std::vector<Point>& v) {
  const std::size_t n = v.size();
  if (n < 3) return false;
  // a tolerance relative to the edge lengths, for pieces whose vertices came through merges
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
    const double scale = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(c.x - b.x, c.y - b.y);
    if (cross(a, b, c) < -1e-12 * scale) return false;
  }
  return true;
}

}  // namespace usv::polygon

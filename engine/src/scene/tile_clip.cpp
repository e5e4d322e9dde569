#include "scene/tile_clip.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {
namespace {

using polygon::Point;

// Keeps the part of `in` on the side of the line through `axis` = value where sign (p - value)
// >= 0 (sign +1 keeps the larger side), into `out`.
void clip(const std::vector<Point>& in, int axis, double value, double sign,
          std::vector<Point>& out) {
  out.clear();
  const auto side = [&](const Point& p) { return sign * ((axis == 0 ? p.x : p.y) - value); };
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Point a = in[i], b = in[(i + 1) % in.size()];
    const double sa = side(a), sb = side(b);
    if (sa >= 0) out.push_back(a);
    if ((sa >= 0) != (sb >= 0)) {
      const double t = sa / (sa - sb);
      out.push_back(Point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
}

void drop_repeats(std::vector<Point>& v) {
  std::vector<Point> kept;
  for (const Point& p : v) {
    if (kept.empty() || std::hypot(p.x - kept.back().x, p.y - kept.back().y) > 1e-6) {
      kept.push_back(p);
    }
  }
  while (kept.size() > 1 &&
         std::hypot(kept.front().x - kept.back().x, kept.front().y - kept.back().y) <= 1e-6) {
    kept.pop_back();
  }
  v.swap(kept);
}

}  // namespace

std::vector<std::vector<Point>> clip_to_tiles(const std::vector<Point>& piece, double tile) {
  double x0 = piece[0].x, x1 = x0, y0 = piece[0].y, y1 = y0;
  for (const Point& p : piece) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const int i0 = static_cast<int>(std::floor(x0 / tile)),
            i1 = static_cast<int>(std::floor(x1 / tile));
  const int j0 = static_cast<int>(std::floor(y0 / tile)),
            j1 = static_cast<int>(std::floor(y1 / tile));
  std::vector<std::vector<Point>> parts;
  if (i0 == i1 && j0 == j1) return {piece};
  std::vector<Point> a, b;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      clip(piece, 0, i * tile, +1, a);
      clip(a, 0, (i + 1) * tile, -1, b);
      clip(b, 1, j * tile, +1, a);
      clip(a, 1, (j + 1) * tile, -1, b);
      drop_repeats(b);
      if (b.size() >= 3 && polygon::signed_area(b) > 1e-6) parts.push_back(b);
    }
  }
  return parts;
}

}  // namespace usv::detail

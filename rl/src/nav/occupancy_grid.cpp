// Rasterising a chart's charted obstacles (usvrl/nav/occupancy_grid.hpp). Each obstacle touches
// only the cells of its bounding box widened by the reach, so building the 2000 x 2000 grid of a
// 1 km chart costs about the area the obstacles cover, not cells times obstacles.
#include "usvrl/nav/occupancy_grid.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace usv::rl::nav {
namespace {

constexpr double kMaxCells = 268435456.0;  // 2^28: 256 MB of cells, and the planner's 9 B each

double segment_distance(polygon::Point a, polygon::Point b, double px, double py) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double length_sq = ex * ex + ey * ey;
  double t = length_sq > 0 ? ((px - a.x) * ex + (py - a.y) * ey) / length_sq : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * ex), py - (a.y + t * ey));
}

}  // namespace

OccupancyGrid::OccupancyGrid(const ChartSpec& chart, const GridSettings& s) : cell_(s.cell) {
  if (!(s.cell >= 0.05 && s.cell <= 100)) {
    throw InputError("grid cell " + std::to_string(s.cell) + " m out of range [0.05, 100]");
  }
  if (!(s.hull_half_width >= 0 && s.margin >= 0)) {
    throw InputError("grid inflation: hull half-width and margin must be >= 0");
  }
  const double cells = std::ceil(chart.width / s.cell) * std::ceil(chart.height / s.cell);
  if (cells > kMaxCells) {
    throw InputError(chart.source + ": a " + std::to_string(s.cell) + " m grid of the chart has " +
                     std::to_string(cells) + " cells, more than 2^28");
  }
  nx_ = static_cast<int>(std::ceil(chart.width / s.cell));
  ny_ = static_cast<int>(std::ceil(chart.height / s.cell));
  blocked_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  const double reach = s.inflation() + s.cell * std::sqrt(0.5);
  for (std::size_t k = 0; k < chart.obstacles.size(); ++k) {
    const ChartObstacle& o = chart.obstacles[k];
    if (!o.charted) continue;
    charted_.push_back(o);
    charted_index_.push_back(static_cast<int>(k));
    rasterise(o, reach);
  }
  label_areas();
}

OccupancyGrid::OccupancyGrid(int nx, int ny, double cell, std::vector<std::uint8_t> blocked)
    : nx_(nx), ny_(ny), cell_(cell), blocked_(std::move(blocked)) {
  if (nx < 1 || ny < 1 || blocked_.size() != static_cast<std::size_t>(nx) * ny) {
    throw InputError("occupancy grid: " + std::to_string(blocked_.size()) + " cells for " +
                     std::to_string(nx) + " x " + std::to_string(ny));
  }
  label_areas();
}

void OccupancyGrid::label_areas() {
  // runs of free cells row by row, joined (union-find) with the runs they overlap in the row
  // below: 4-connectivity at the cost of a pass over the cells plus one per run
  std::vector<int> run_begin, run_end, run_parent, row_first(ny_ + 1, 0);
  for (int j = 0; j < ny_; ++j) {
    row_first[j] = static_cast<int>(run_begin.size());
    const std::uint8_t* row = &blocked_[static_cast<std::size_t>(j) * nx_];
    for (int i = 0; i < nx_;) {
      if (row[i] != 0) {
        ++i;
        continue;
      }
      const int begin = i;
      while (i < nx_ && row[i] == 0) ++i;
      run_begin.push_back(begin);
      run_end.push_back(i);
      run_parent.push_back(static_cast<int>(run_parent.size()));
    }
  }
  row_first[ny_] = static_cast<int>(run_begin.size());
  const auto root = [&](int r) {
    while (run_parent[r] != r) r = run_parent[r] = run_parent[run_parent[r]];
    return r;
  };
  for (int j = 1; j < ny_; ++j) {
    int a = row_first[j - 1], b = row_first[j];
    while (a < row_first[j] && b < row_first[j + 1]) {
      if (run_begin[a] < run_end[b] && run_begin[b] < run_end[a]) {
        const int ra = root(a), rb = root(b);
        if (ra != rb) run_parent[std::max(ra, rb)] = std::min(ra, rb);
      }
      if (run_end[a] < run_end[b]) {
        ++a;
      } else {
        ++b;
      }
    }
  }
  // consecutive labels from 1, in order of each area's first run
  area_.assign(blocked_.size(), 0);
  std::vector<std::uint32_t> label(run_begin.size(), 0);
  std::uint32_t next = 0;
  for (int j = 0; j < ny_; ++j) {
    for (int r = row_first[j]; r < row_first[j + 1]; ++r) {
      std::uint32_t& l = label[root(r)];
      if (l == 0) l = ++next;
      std::fill(&area_[static_cast<std::size_t>(j) * nx_ + run_begin[r]],
                &area_[static_cast<std::size_t>(j) * nx_ + run_end[r]], l);
    }
  }
}

bool OccupancyGrid::inside(double x, double y) const {
  return x >= 0 && y >= 0 && x < nx_ * cell_ && y < ny_ * cell_;
}

bool OccupancyGrid::blocked_at(double x, double y) const {
  if (!inside(x, y)) return true;
  return blocked(std::min(nx_ - 1, static_cast<int>(x / cell_)),
                 std::min(ny_ - 1, static_cast<int>(y / cell_)));
}

void OccupancyGrid::rasterise(const ChartObstacle& o, double reach) {
  if (chart_shape(o.kind) == ChartShape::kPolygon) {
    fill_polygon(o, reach);
    return;
  }
  double half_x = o.radius, half_y = o.radius;
  if (chart_shape(o.kind) == ChartShape::kBox) {
    const double c = std::fabs(std::cos(o.yaw)), s = std::fabs(std::sin(o.yaw));
    half_x = 0.5 * (o.length * c + o.width * s);
    half_y = 0.5 * (o.length * s + o.width * c);
  }
  const int i0 = std::max(0, static_cast<int>(std::floor((o.x - half_x - reach) / cell_)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((o.x + half_x + reach) / cell_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((o.y - half_y - reach) / cell_)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((o.y + half_y + reach) / cell_)));
  for (int j = j0; j <= j1; ++j) {
    const double y = (j + 0.5) * cell_;
    std::uint8_t* row = &blocked_[static_cast<std::size_t>(j) * nx_];
    for (int i = i0; i <= i1; ++i) {
      if (row[i] == 0 && chart_footprint_gap(o, (i + 0.5) * cell_, y) < reach) row[i] = 1;
    }
  }
}

void OccupancyGrid::fill_polygon(const ChartObstacle& o, double reach) {
  const std::vector<polygon::Point>& v = o.vertices;
  const std::size_t n = v.size();
  double lo_y = v[0].y, hi_y = v[0].y;
  for (const polygon::Point& p : v) {
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  // interior: cell centres between pairs of edge crossings of each row's centre line
  std::vector<double> crossings;
  const int j0 = std::max(0, static_cast<int>(std::floor(lo_y / cell_)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor(hi_y / cell_)));
  for (int j = j0; j <= j1; ++j) {
    const double y = (j + 0.5) * cell_;
    crossings.clear();
    for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
      if ((v[a].y > y) != (v[b].y > y)) {
        crossings.push_back(v[a].x + (y - v[a].y) * (v[b].x - v[a].x) / (v[b].y - v[a].y));
      }
    }
    std::sort(crossings.begin(), crossings.end());
    std::uint8_t* row = &blocked_[static_cast<std::size_t>(j) * nx_];
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      const int i0 = std::max(0, static_cast<int>(std::ceil(crossings[k] / cell_ - 0.5)));
      const int i1 =
          std::min(nx_ - 1, static_cast<int>(std::floor(crossings[k + 1] / cell_ - 0.5)));
      for (int i = i0; i <= i1; ++i) row[i] = 1;
    }
  }
  // the band: capsules of radius `reach` around every edge
  for (std::size_t a = 0; a < n; ++a) {
    const polygon::Point p = v[a], q = v[(a + 1) % n];
    const int i0 = std::max(0, static_cast<int>(std::floor((std::min(p.x, q.x) - reach) / cell_)));
    const int i1 =
        std::min(nx_ - 1, static_cast<int>(std::floor((std::max(p.x, q.x) + reach) / cell_)));
    const int ja = std::max(0, static_cast<int>(std::floor((std::min(p.y, q.y) - reach) / cell_)));
    const int jb =
        std::min(ny_ - 1, static_cast<int>(std::floor((std::max(p.y, q.y) + reach) / cell_)));
    for (int j = ja; j <= jb; ++j) {
      const double y = (j + 0.5) * cell_;
      std::uint8_t* row = &blocked_[static_cast<std::size_t>(j) * nx_];
      for (int i = i0; i <= i1; ++i) {
        if (row[i] == 0 && segment_distance(p, q, (i + 0.5) * cell_, y) < reach) row[i] = 1;
      }
    }
  }
}

std::string OccupancyGrid::nearest_obstacle(double x, double y) const {
  int best = -1;
  double best_gap = INFINITY;
  for (std::size_t k = 0; k < charted_.size(); ++k) {
    const double gap = chart_footprint_gap(charted_[k], x, y);
    if (gap < best_gap) {
      best_gap = gap;
      best = static_cast<int>(k);
    }
  }
  if (best < 0) return "";
  char text[160];
  std::snprintf(text, sizeof text, "%s (obstacle %d), gap %.2f m",
                chart_kind_name(charted_[best].kind), charted_index_[best], best_gap);
  return text;
}

}  // namespace usv::rl::nav

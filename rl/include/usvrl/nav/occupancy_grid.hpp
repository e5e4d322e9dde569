#pragma once
/// @file occupancy_grid.hpp
/// The global planner's map (Sec. 4.3: "the raster map of the scene"): a grid over a chart's
/// area whose blocked cells are those too close to a charted obstacle. Uncharted obstacles are
/// left out: the planner knows only the chart, and the local policy avoids the rest.

#include "usv/chart.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl::nav {

/// How the grid is built.
struct GridSettings {
  double cell = 0.5;               // [m] cell side
  double hull_half_width = 0.225;  // [m] half the hull's beam (the USV100's 0.45 m)
  double margin = 1.0;             // [m] water kept beyond the hull's side
  /// [m] the gap from every charted footprint that every point of a free cell keeps.
  double inflation() const { return hull_half_width + margin; }
};

/// Cells of side `cell` over [0, nx cell] x [0, ny cell], row-major (index = j nx + i), cell
/// (i, j) covering [i cell, (i + 1) cell) x [j cell, (j + 1) cell).
class OccupancyGrid {
 public:
  /// Rasterises the charted obstacles of `chart`, each over its own bounding box widened by the
  /// inflation only: a cell is blocked when its centre lies within inflation + cell / sqrt(2)
  /// of a footprint, so that every point of a free cell keeps the inflation. Polygons are
  /// filled by scanlines (interior) and capsules around their edges (the band). Throws
  /// InputError for a cell outside [0.05, 100] m, settings below zero or more than 2^28 cells.
  OccupancyGrid(const ChartSpec& chart, const GridSettings& settings);

  /// A grid of given cells (`blocked` nx x ny, 1 = blocked), for tests and other maps.
  OccupancyGrid(int nx, int ny, double cell, std::vector<std::uint8_t> blocked);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell() const { return cell_; }
  bool blocked(int i, int j) const { return blocked_[static_cast<std::size_t>(j) * nx_ + i] != 0; }
  /// Whether (x, y) [m] lies in a blocked cell or outside the grid.
  bool blocked_at(double x, double y) const;
  bool inside(double x, double y) const;
  const std::vector<std::uint8_t>& cells() const { return blocked_; }
  /// The connected water area of a free cell (0 for blocked cells). Without corner cutting,
  /// 8-connected paths join exactly the cells that 4-connected ones do, so the areas are the
  /// 4-connected components, labelled once at construction: a goal in another area is refused
  /// without a search.
  std::uint32_t area(int index) const { return area_[index]; }
  /// The charted obstacle nearest (x, y) and its gap [m], for messages ("" without a chart).
  std::string nearest_obstacle(double x, double y) const;

 private:
  void rasterise(const ChartObstacle& o, double reach);
  void fill_polygon(const ChartObstacle& o, double reach);
  void label_areas();

  int nx_ = 0, ny_ = 0;
  double cell_ = 0.5;
  std::vector<std::uint8_t> blocked_;   // (ny x nx) [-] 1 where blocked
  std::vector<std::uint32_t> area_;     // (ny x nx) [-] water area label, 0 where blocked
  std::vector<ChartObstacle> charted_;  // the obstacles rasterised, for messages
  std::vector<int> charted_index_;      // their indices in the chart
};

}  // namespace usv::rl::nav

#pragma once
// The picture of `usv chart check --picture`: the whole chart seen from above, charted
// obstacles by kind, uncharted ones in red, the missions and, when given, their planned paths.

#include "usvplot/chart.hpp"

#include "usv/chart.hpp"
#include "usv/polygon.hpp"

#include <string>
#include <vector>

namespace usv::cli {

/// A square of the chart [m].
struct ChartWindow {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool touches(double x, double y, double reach) const {
    return x + reach >= x0 && x - reach <= x1 && y + reach >= y0 && y - reach <= y1;
  }
};

/// Adds `obstacles` to `scene`: charted ones by kind, uncharted ones in red; cylinders drawn at
/// least `min_radius` across (a buoy stays a dot at kilometre scale); only those touching
/// `window` when one is given.
void add_chart_obstacles(plot::Scene& scene, const std::vector<ChartObstacle>& obstacles,
                         double min_radius, const ChartWindow* window = nullptr);

/// Writes the picture (.svg or .png, atomically); InputError on a bad path or extension.
void save_chart_picture(const ChartSpec& chart,
                        const std::vector<std::vector<polygon::Point>>& paths,
                        const std::string& path);

}  // namespace usv::cli

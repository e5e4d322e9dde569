#pragma once
// The picture of `usv chart check --picture`: the whole chart seen from above, charted
// obstacles by kind, uncharted ones in red, the missions and, when given, their planned paths.

#include "usv/chart.hpp"
#include "usv/polygon.hpp"

#include <string>
#include <vector>

namespace usv::cli {

/// Writes the picture (.svg or .png, atomically); InputError on a bad path or extension.
void save_chart_picture(const ChartSpec& chart,
                        const std::vector<std::vector<polygon::Point>>& paths,
                        const std::string& path);

}  // namespace usv::cli

#pragma once
// The picture of `usv navigate --picture`, like the paper's Fig. 19: the whole chart with the
// planned paths, local targets and driven tracks of the first missions, beside zoomed insets of
// the encounters: collisions first, then the closest passes of uncharted obstacles.

#include "usvrl/nav/mission_runner.hpp"

#include "usv/chart.hpp"

#include <string>

namespace usv::cli {

/// Writes the picture (.svg or .png, atomically); `missions_drawn` missions in full on the
/// chart, every mission's planned path thin.
void save_navigation_picture(const ChartSpec& chart, const rl::nav::NavigationRun& run,
                             int missions_drawn, const std::string& path);

}  // namespace usv::cli

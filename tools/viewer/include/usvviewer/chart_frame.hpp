#pragma once
/// @file chart_frame.hpp
/// A Frame of a chart scene: the square of the chart around the boat (the whole chart would
/// make a 0.45 m hull a speck), with the chart's obstacles and the world's drawn uncharted ones
/// that touch it, the planned path and the track, all relative to the window's corner.

#include "usvviewer/frame.hpp"

#include "usv/chart.hpp"

#include <vector>

namespace usv::viewer {

/// Fills `frame` from world 0 of `env` (a chart scene) with a window of `side` metres centred on
/// the boat, its corner on whole metres; `obstacles` are what the world holds (the chart's and
/// its drawn ones), `planned` and `track` [m] chart positions.
void capture_chart_frame(const BatchEnv& env, const std::vector<ChartObstacle>& obstacles,
                         const std::vector<polygon::Point>& planned,
                         const std::vector<polygon::Point>& track, double side, Frame& frame);

}  // namespace usv::viewer

#pragma once
/// @file chart_scenario.hpp
/// Scenarios on a chart (Sec. 4.3): a kilometre map under the boat, its obstacles a static scene
/// that every world shares behind a spatial index (docs/environment.md#chart-scenes).

#include "usv/chart.hpp"
#include "usv/scenario.hpp"

namespace usv {

/// A scenario whose water is `chart`: the arena becomes the chart's area and the water the
/// chart's; the chart's obstacles, charted and uncharted (polygons decomposed into convex
/// pieces), become a static scene shared by all worlds behind a uniform-grid index; its drums
/// sleep at their charted places and drift once a boat comes near; `[uncharted_random]` is
/// drawn for each world at every reset by draw_uncharted(chart, EnvConfig::seed, world key).
/// The chart replaces base's layout (its obstacles, [generator] and arena); the vessel, lidar,
/// reward, step and episode rules stay base's. The goal-distance observation keeps base's
/// scale (its arena diagonal when base leaves observation.goal_distance_scale at 0), so a
/// policy sees a goal as it did in training whatever the map's size. Starts are drawn anywhere
/// on the water with the goal at a distance in [min_goal_distance, max_goal_distance] and a
/// uniform bearing.
ScenarioSpec chart_scenario(const ScenarioSpec& base, const ChartSpec& chart);

}  // namespace usv

#include "usv/chart_scenario.hpp"

#include <cmath>
#include <memory>

namespace usv {

ScenarioSpec chart_scenario(const ScenarioSpec& base, const ChartSpec& chart) {
  ScenarioSpec s = base;
  s.name = base.name + "@" + chart.name;
  s.obstacles.clear();
  s.generator.reset();
  s.arena_width = chart.width;
  s.arena_height = chart.height;
  s.water = chart.water;
  if (s.observation.goal_distance_scale <= 0) {
    s.observation.goal_distance_scale = std::hypot(base.arena_width, base.arena_height);
  }
  s.episode.start = StartRule::kRandom;
  s.episode.obstacle_jitter = 0;
  s.chart = std::make_shared<const ChartSpec>(chart);
  return s;
}

}  // namespace usv

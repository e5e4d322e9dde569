// Fuzz harness: chart files (docs/chart-format.md) through parse_chart, then what the planner
// and the engine do next with an accepted chart: convex pieces of every polygon, the uncharted
// draw of a mission, a coarse occupancy grid and a plan of each mission.
#include "fuzz_input.hpp"
#include "usvrl/nav/global_planner.hpp"

#include "usv/chart.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = usv::fuzz::bytes(data, size);
  usv::fuzz::accepts([&] {
    const usv::ChartSpec chart = usv::parse_chart(text, "fuzz.toml");
    for (const usv::ChartObstacle& o : chart.obstacles) {
      if (!o.vertices.empty()) usv::polygon::decompose_convex(o.vertices);
    }
    usv::draw_uncharted(chart, 1, 0);
    usv::rl::nav::GridSettings settings;
    settings.cell = 10.0;  // coarse: a fuzzed area may be 100 km wide
    const usv::rl::nav::OccupancyGrid grid(chart, settings);
    usv::rl::nav::GlobalPlanner planner(grid);
    for (const usv::ChartMission& m : chart.missions) {
      planner.plan(m.start_x, m.start_y, m.goal_x, m.goal_y);
    }
  });
  return 0;
}

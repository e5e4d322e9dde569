// Fuzz harness: mission replays (docs/navigation.md#replay) through load_replay, as
// `usv view --replay` reads them, then what the viewer does next with an accepted replay: its
// player re-runs the mission in the harness's own scene (phase 2's boat on a 1 km chart with one
// uncharted buoy, the files a replay names being someone else's) for at most 64 actions.
#include "fuzz_input.hpp"
#include "usvrl/nav/global_planner.hpp"
#include "usvrl/nav/mission_runner.hpp"
#include "usvrl/nav/missions.hpp"

#include "usv/scenario.hpp"

#include <algorithm>

namespace {

namespace nav = usv::rl::nav;

// Open water, 1 km square, one uncharted buoy on the line y = 500 (tests/rl/nav's chart).
usv::ChartSpec one_buoy_chart() {
  usv::ChartSpec c;
  c.name = "one-buoy";
  c.source = "one-buoy.toml";
  c.width = c.height = 1000;
  usv::ChartObstacle buoy;
  buoy.kind = usv::ChartKind::kBuoy;
  buoy.charted = false;
  buoy.x = 150;
  buoy.y = 500;
  buoy.radius = 0.4;
  buoy.height = 0.8;
  c.obstacles.push_back(buoy);
  return c;
}

// Seeds: replays that `usv navigate --record` writes (run_missions, save_replay), pursuit on
// the chart above, the first 24 actions of a mission past the buoy and the whole of a short one.
void write_seeds(const std::string& dir, const usv::ChartSpec& chart,
                 const usv::ScenarioSpec& base) {
  nav::GridSettings settings;
  settings.cell = 1.0;
  const nav::OccupancyGrid grid(chart, settings);
  nav::GlobalPlanner planner(grid);
  nav::RunOptions options;
  options.settings.controller = nav::ControllerKind::kPursuit;
  options.record_mission = 0;
  const double goals[2] = {260, 112};
  for (int k = 0; k < 2; ++k) {
    nav::PlannedMission m;
    m.mission = usv::ChartMission{100, 500, 0.0, goals[k], 500};
    m.plan = planner.plan(100, 500, goals[k], 500);
    nav::NavigationRun run = nav::run_missions(chart, base, grid, {m}, nullptr, options);
    nav::MissionReplay& replay = run.replay;
    replay.map = "one-buoy.toml";
    replay.scenario = "scenarios/phase2.toml";
    if (k == 0) replay.steps.resize(std::min<std::size_t>(replay.steps.size(), 24));
    nav::save_replay(replay, dir + (k == 0 ? "/past-buoy.json" : "/short.json"));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const usv::ChartSpec chart = one_buoy_chart();
  static const usv::ScenarioSpec base = usv::load_scenario_file(USV_SCENARIO_DIR "/phase2.toml");
  static const bool seeds_written = [] {
    const std::string dir = usv::fuzz::seed_folder();
    if (!dir.empty()) write_seeds(dir, chart, base);
    return !dir.empty();
  }();
  static_cast<void>(seeds_written);
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".json");
  usv::fuzz::accepts([&] {
    const nav::MissionReplay replay = nav::load_replay(path);
    nav::ReplayPlayer player(nav::navigation_scenario(base, chart, replay.max_steps), replay);
    for (int k = 0; k < 64 && player.step(); ++k) {
    }
  });
  return 0;
}

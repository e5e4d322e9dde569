// usv view --replay (usvviewer/replay_view.hpp).
#include "usvviewer/replay_view.hpp"

#include "usvrl/nav/mission_replay.hpp"
#include "usvrl/nav/mission_runner.hpp"
#include "usvviewer/chart_frame.hpp"

#include "usv/chart.hpp"
#include "usv/scenario.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace usv::viewer {
namespace {

constexpr const char* kReplayHelp =
    "space: pause   .: one step   + / -: faster / slower\n"
    "r: restart the mission   q / esc: quit";

}  // namespace

ReplayViewSummary run_replay_view(const ReplayViewOptions& options) {
  const rl::nav::MissionReplay replay = rl::nav::load_replay(options.replay);
  const ChartSpec chart = load_chart_file(replay.map);
  const ScenarioSpec scene =
      rl::nav::navigation_scenario(load_scenario_file(replay.scenario), chart, replay.max_steps);
  // what the world holds: the chart's obstacles and the ones drawn for it
  std::vector<ChartObstacle> obstacles = chart.obstacles;
  for (const ChartObstacle& o : draw_uncharted(chart, replay.seed, replay.world_key)) {
    obstacles.push_back(o);
  }
  Session session(options.session, describe(scene).action_period);
  auto player = std::make_unique<rl::nav::ReplayPlayer>(scene, replay);
  std::vector<polygon::Point> track;
  Frame frame;
  float action[2] = {0, 0};
  const std::string name = std::filesystem::path(options.replay).filename().string();
  const auto show = [&] {
    capture_chart_frame(player->env(), obstacles, replay.planned, track, options.window, frame);
    frame.push = action[0];
    frame.turn = action[1];
    const int k = player->steps_done();
    const bool policy = k > 0 && replay.steps[k - 1].policy;
    char line[160];
    std::snprintf(line, sizeof line, "%s: mission of world %u, %s controller, recorded: %s",
                  name.c_str(), replay.world_key, replay.controller.c_str(),
                  outcome_name(replay.outcome));
    char where[160];
    std::snprintf(where, sizeof where, "action %d of %zu at (%.0f, %.0f) m, %s at the helm", k,
                  replay.steps.size(), frame.hull_x + frame.origin_x, frame.hull_y + frame.origin_y,
                  policy ? "policy" : "pursuit");
    frame.status = {line, where};
    if (player->max_pose_error() > 1e-6) {
      frame.status.push_back("REPLAY LEFT THE RECORDING (another engine build?)");
    }
    frame.help = kReplayHelp;
    session.present(frame);
  };
  show();
  while (session.wait_for_action()) {
    if (session.take_restart()) {
      player = std::make_unique<rl::nav::ReplayPlayer>(scene, replay);
      track.clear();
    }
    session.take_next();
    const State& state = player->env().state();
    track.push_back({state.hull_x[0], state.hull_y[0]});
    if (!player->step()) break;
    const rl::nav::ReplayStep& s = replay.steps[player->steps_done() - 1];
    action[0] = s.push;
    action[1] = s.turn;
    session.end_action();
    show();
  }
  session.finish();
  ReplayViewSummary summary;
  summary.steps = player->steps_done();
  summary.outcome = player->outcome();
  summary.recorded = replay.outcome;
  summary.max_pose_error = player->max_pose_error();
  return summary;
}

}  // namespace usv::viewer

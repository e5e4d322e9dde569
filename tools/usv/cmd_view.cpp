// usv view: watch a policy drive, replay a demonstration set (docs/teleop.md) or a mission of
// usv navigate (docs/navigation.md#replay).
#include "commands.hpp"
#include "usvviewer/replay_view.hpp"
#include "usvviewer/view.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void add_view_command(CLI::App& app) {
  struct Options {
    std::string scenario = "phase1";
    viewer::ViewOptions view;
    std::string replay;
    double window = 40;
    bool fast = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* view = app.add_subcommand(
      "view",
      "watch a policy drive live (--policy), replay a demonstration set (--demos) or a mission "
      "of usv navigate --record (--replay), with pause, single step and speed (docs/teleop.md)");
  view->add_option("--scenario", o->scenario, "scenario name or file")->capture_default_str();
  CLI::Option* policy = view->add_option("--policy", o->view.policy, "policy file");
  CLI::Option* demos = view->add_option("--demos", o->view.demos, "demonstration file");
  CLI::Option* replay =
      view->add_option("--replay", o->replay, "mission replay of usv navigate --record");
  policy->excludes(demos);
  demos->excludes(policy);
  replay->excludes(policy)->excludes(demos);
  view->add_option("--window", o->window, "--replay: side of the square around the boat [m]")
      ->check(CLI::Range(5.0, 2000.0))
      ->capture_default_str();
  view->add_option("--seed", o->view.seed, "env seed of the policy's episodes")
      ->capture_default_str();
  view->add_option("--episodes", o->view.episodes, "quit after this many episodes (0: never)")
      ->check(CLI::Range(0, 1000000));
  view->add_option("--speed", o->view.session.speed, "initial speed (simulated s per s)")
      ->check(CLI::Range(1.0 / 16, 64.0))
      ->capture_default_str();
  view->add_option("--script", o->view.session.script,
                   "key script: lines `<sim_time_s> <key> down|up` replacing the keyboard");
  view->add_flag("--fast", o->fast, "as fast as possible instead of in real time");
  view->add_option("--screenshot", o->view.session.screenshot, "PNG of the window");
  view->add_option("--screenshot-at", o->view.session.screenshot_at,
                   "simulated time [s] of the screenshot (default: at the end)")
      ->check(CLI::Range(0.0, 1e9));
  view->callback([o] {
    if (!o->replay.empty()) {
      viewer::ReplayViewOptions r;
      r.replay = o->replay;
      r.window = o->window;
      r.session = o->view.session;
      r.session.title = "usv view: " + o->replay;
      r.session.real_time = !o->fast;
      r.session.speed_keys = true;
      const viewer::ReplayViewSummary s = viewer::run_replay_view(r);
      std::printf("replayed %d actions; the replay %s its recording (largest pose gap %.2g m)\n",
                  s.steps, s.max_pose_error < 1e-6 ? "kept to" : "LEFT", s.max_pose_error);
      return;
    }
    viewer::ViewOptions& v = o->view;
    v.scenario = load_scenario_file(resolve_scenario_path(o->scenario));
    v.session.title = "usv view: " + v.scenario.name;
    v.session.real_time = !o->fast;
    v.session.speed_keys = true;
    const viewer::ViewSummary s = viewer::run_view(v);
    std::printf("viewed %d episodes: %d success, %d collision, %d lost", s.episodes, s.success,
                s.collision, s.lost);
    if (!v.demos.empty()) std::printf("; %d replays left their recording", s.replay_mismatches);
    std::printf("\n");
  });
}

}  // namespace usv::cli

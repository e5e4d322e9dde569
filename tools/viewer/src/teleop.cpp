// usv teleop: the person's episodes, recorded as demonstrations (usvviewer/teleop.hpp).
#include "usvviewer/teleop.hpp"

#include "usvrl/policy/traffic_pilots.hpp"
#include "usvviewer/demo_recorder.hpp"
#include "usvviewer/frame.hpp"

#include "usv/env.hpp"

#include <string>

namespace usv::viewer {
namespace {

constexpr const char* kTeleopHelp =
    "up: push (held: ramps up; released: returns)\n"
    "down: brake   left / right: turn to port / starboard\n"
    "space: pause   .: one step   r: discard, new episode\n"
    "q / esc: quit (saved episodes are kept)";

// An episode left unfinished is never stored (Sec. 3.2): counted as discarded.
void count_unfinished(const DemoRecorder& recorder, TeleopSummary& summary) {
  if (recorder.current_steps() > 0) {
    ++summary.discarded;
    summary.discarded_steps += recorder.current_steps();
  }
}

// The status line of the episode that just ended.
std::string episode_line(const BatchEnv& env, bool saved) {
  const EpisodeRecord& r = env.episode_records()[0];
  return "episode " + std::to_string(env.state().world_episode[0] - 1) + ": " +
         outcome_name(r.outcome) + " after " + std::to_string(r.length) + " steps, " +
         (saved ? "saved" : "not kept");
}

}  // namespace

TeleopSummary run_teleop(const TeleopOptions& options) {
  const ScenarioSpec& scenario = options.scenario;
  EnvConfig config;
  BatchEnv probe(scenario, config);
  DemoRecorder recorder(options.out, scenario.name, probe.obs_dim(), options.successes_only);
  TeleopSummary summary;
  summary.loaded = recorder.loaded_episodes();
  summary.seed = options.seed ? *options.seed : recorder.largest_seed() + 1;
  // one world, as in training: the same resets, rewards and same-step auto-reset
  config.seed = summary.seed;
  BatchEnv env(scenario, config);
  rl::attach_traffic_pilots(env, 1);
  const double action_period = env.spec().action_period;
  Session session(options.session, action_period);
  KeyRamp ramp(options.ramp);
  Frame frame;
  std::string last_line = "no episode finished yet";
  float episode_return = 0;
  const auto show = [&] {
    capture_frame(env, frame);
    frame.push = ramp.push();
    frame.turn = ramp.turn();
    frame.episode_return = episode_return;
    frame.status = {"scenario " + scenario.name + ", seed " + std::to_string(summary.seed) +
                        " -> " + options.out,
                    "saved " + std::to_string(recorder.saved_episodes()) + " this session, " +
                        std::to_string(recorder.demos().episodes.size()) + " in the file",
                    last_line};
    frame.help = kTeleopHelp;
    session.present(frame);
  };
  show();
  while (session.wait_for_action()) {
    if (session.take_restart()) {
      // R: the episode so far is discarded and a new one begins
      count_unfinished(recorder, summary);
      recorder.discard();
      env.reset();
      ramp.reset();
      frame.track_x.clear();
      frame.track_y.clear();
      episode_return = 0;
      last_line = "episode discarded (r)";
    }
    // one action of 0.1 s from the keys held during it
    ramp.advance(session.keys(), action_period);
    frame.track_x.push_back(static_cast<float>(env.state().hull_x[0]));
    frame.track_y.push_back(static_cast<float>(env.state().hull_y[0]));
    const float action[2] = {ramp.push(), ramp.turn()};
    recorder.begin_step(env, action[0], action[1]);
    env.step(action);
    episode_return += env.rewards()[0];
    const int kept_before = recorder.saved_episodes();
    recorder.end_step(env, summary.seed);
    session.end_action();
    if (env.terminated()[0] || env.truncated()[0]) {
      last_line = episode_line(env, recorder.saved_episodes() > kept_before);
      frame.track_x.clear();
      frame.track_y.clear();
      episode_return = 0;
      ramp.reset();
    }
    show();
    if (options.max_episodes > 0 && recorder.saved_episodes() >= options.max_episodes) break;
  }
  session.finish();
  // whatever is in progress is incomplete
  count_unfinished(recorder, summary);
  summary.saved = recorder.saved_episodes();
  summary.dropped = recorder.dropped_episodes();
  summary.total = static_cast<int>(recorder.demos().episodes.size());
  return summary;
}

}  // namespace usv::viewer

// usv teleop: drive the USV with the keyboard and record demonstrations (docs/teleop.md).
#include "commands.hpp"
#include "usvviewer/teleop.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void add_teleop_command(CLI::App& app) {
  struct Options {
    std::string scenario = "phase1";
    viewer::TeleopOptions teleop;
    std::uint64_t seed = 0;
    bool realtime = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* teleop = app.add_subcommand(
      "teleop",
      "drive the USV with the arrow keys, one action per 0.1 s in real time, and append every "
      "complete episode to a demonstration file (docs/teleop.md)");
  teleop->add_option("--scenario", o->scenario, "scenario name or file")->capture_default_str();
  teleop->add_option("--out", o->teleop.out, "demo file to append to (.json: JSON, else binary)")
      ->required();
  CLI::Option* seed = teleop->add_option(
      "--seed", o->seed, "env seed (default: 1, or 1 + the largest seed already in the file)");
  teleop->add_flag("--successes-only", o->teleop.successes_only,
                   "keep only episodes that reach the goal (default: every complete episode)");
  teleop
      ->add_option("--max-episodes", o->teleop.max_episodes,
                   "quit after this many saved episodes (0: when you quit)")
      ->check(CLI::Range(0, 1000000));
  teleop->add_option("--script", o->teleop.session.script,
                     "key script: lines `<sim_time_s> <key> down|up` replacing the keyboard");
  teleop->add_flag("--realtime", o->realtime, "pace a --script in real time (default: at once)");
  teleop->add_option("--screenshot", o->teleop.session.screenshot, "PNG of the window");
  teleop
      ->add_option("--screenshot-at", o->teleop.session.screenshot_at,
                   "simulated time [s] of the screenshot (default: at the end)")
      ->check(CLI::Range(0.0, 1e9));
  teleop->callback([o, seed] {
    viewer::TeleopOptions& t = o->teleop;
    t.scenario = load_scenario_file(resolve_scenario_path(o->scenario));
    if (seed->count() > 0) t.seed = o->seed;
    t.session.title = "usv teleop: " + t.scenario.name;
    t.session.real_time = t.session.script.empty() || o->realtime;
    const viewer::TeleopSummary s = viewer::run_teleop(t);
    std::printf(
        "teleop on %s, seed %llu: %d episodes saved, %d not kept, %d incomplete discarded "
        "(%d steps); %s holds %d episodes (%d before)\n",
        t.scenario.name.c_str(), static_cast<unsigned long long>(s.seed), s.saved, s.dropped,
        s.discarded, s.discarded_steps, t.out.c_str(), s.total, s.loaded);
  });
}

}  // namespace usv::cli

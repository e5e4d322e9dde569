// usv demos generate|check: demonstration sets (docs/demos.md).
#include "cli_support.hpp"
#include "commands.hpp"
#include "usvrl/demos/demos.hpp"

#include "usv/env.hpp"

#include <cstdio>
#include <string>

namespace usv::cli {

void add_demos_command(CLI::App& app) {
  CLI::App* demos = app.add_subcommand("demos", "demonstration sets (docs/demos.md)");
  demos->require_subcommand(1);
  struct Options {
    std::string scenario = "phase1";
    int episodes = 50;
    std::uint64_t seed = 1;
    bool all_outcomes = false;
    std::string out, file;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* generate = demos->add_subcommand(
      "generate",
      "episodes of the scripted expert (full map knowledge, same actuators, 0.1 s "
      "actions); a .json path writes JSON, any other the binary form");
  generate->add_option("--scenario", options->scenario, "scenario name or file")
      ->capture_default_str();
  generate->add_option("--episodes", options->episodes, "complete episodes to keep")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  generate->add_option("--seed", options->seed, "seed")->capture_default_str();
  generate->add_flag("--all-outcomes", options->all_outcomes,
                     "keep collisions and lost episodes too (default: successes only)");
  generate->add_option("--out", options->out, "file to write")->required();
  generate->add_flag("--json", options->json,
                     "print the expert's outcome counts as one JSON object (usv report)");
  generate->callback([options] {
    const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(options->scenario));
    rl::require_demo_memory(scenario, options->episodes, options->out, "--episodes");
    rl::ExpertStats stats;
    const rl::DemoSet set = rl::generate_expert_demos(scenario, options->episodes, options->seed,
                                                      !options->all_outcomes, 16, &stats);
    rl::save_demos(set, options->out);
    if (options->json) {
      print_json({{"scenario", set.scenario},
                  {"file", options->out},
                  {"episodes", stats.episodes},
                  {"success", stats.successes},
                  {"collision", stats.collisions},
                  {"lost", stats.lost},
                  {"transitions", set.transitions()}});
      return;
    }
    std::printf("expert: %d of %d episodes successful (%.1f %%), %d collisions, %d lost\n",
                stats.successes, stats.episodes, 100 * stats.success_rate(), stats.collisions,
                stats.lost);
    std::printf("wrote %s: %zu episodes, %lld transitions of %s (obs_dim %d)\n",
                options->out.c_str(), set.episodes.size(), set.transitions(), set.scenario.c_str(),
                set.obs_dim);
  });
  CLI::App* check = demos->add_subcommand("check", "validate a demonstration file");
  check->add_option("--demos", options->file, "file to check")->required();
  check
      ->add_option("--scenario", options->scenario,
                   "scenario whose observation size the file must match")
      ->capture_default_str();
  check->add_flag("--json", options->json, "print JSON");
  check->callback([options] {
    const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(options->scenario));
    EnvConfig config;
    const BatchEnv env(scenario, config);
    const rl::DemoSet set = rl::load_demos(options->file, env.obs_dim());
    int success = 0;
    for (const rl::DemoEpisode& e : set.episodes) success += e.outcome == rl::DemoOutcome::kSuccess;
    if (options->json) {
      print_json({{"file", options->file},
                  {"scenario", set.scenario},
                  {"obs_dim", set.obs_dim},
                  {"episodes", set.episodes.size()},
                  {"transitions", set.transitions()},
                  {"successes", success}});
      return;
    }
    std::printf("%s: valid; %zu episodes (%d successful), %lld transitions of %s, obs_dim %d\n",
                options->file.c_str(), set.episodes.size(), success, set.transitions(),
                set.scenario.c_str(), set.obs_dim);
  });
}

}  // namespace usv::cli

// usv sil: software in the loop through usv_policy_node (tools/sil,
// docs/deployment.md#software-in-the-loop). Built when Debian's ROS 1 packages are found.
#include "cli_options.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "report_progress.hpp"
#include "sil_run.hpp"
#include "usvrl/eval/statistics.hpp"

#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace usv::cli {
namespace {

struct Options {
  std::string scenario = "test";
  sil::SilSpec spec;
  std::string replay;
  std::vector<std::string> overrides;
  bool json = false;
};

// usv_policy_node beside this program (both are built into the build folder and installed to
// the same bin folder).
std::string default_node() {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "usv_policy_node")
      .string();
}

nlohmann::ordered_json stage_json(const sil::StageLatency& s) {
  return {{"p50", s.p50}, {"p99", s.p99}, {"max", s.max}};
}

void print_json(const sil::SilResult& r) {
  const ros_node::LatencyHistogram& rt = r.round_trip;
  const nlohmann::ordered_json out = {
      {"episodes", r.episodes},
      {"success", r.success},
      {"collision", r.collision},
      {"lost", r.lost},
      {"diverged", r.diverged},
      {"clouds", r.clouds},
      {"timeouts", r.timeouts},
      {"safe_answers", r.safe_answers},
      {"safe_commands", r.safe_commands},
      {"latency_us",
       {{"cloud_to_observation", stage_json(r.observe)},
        {"act", stage_json(r.act)},
        {"publish", stage_json(r.publish)},
        {"round_trip", stage_json({rt.quantile(0.5), rt.quantile(0.99), rt.max()})}}},
      {"mean_episode_s", r.episodes > 0 ? r.episode_s / r.episodes : 0.0},
      {"simulated_s", r.simulated_s},
      {"wall_s", r.wall_s}};
  std::printf("%s\n", out.dump().c_str());
}

void print_table(const sil::SilResult& r) {
  print_outcome_header("episodes");
  print_outcome_row("success", r.success, r.episodes, rl::wilson_interval(r.success, r.episodes));
  print_outcome_row("collision", r.collision, r.episodes,
                    rl::wilson_interval(r.collision, r.episodes));
  print_outcome_row("lost", r.lost, r.episodes, rl::wilson_interval(r.lost, r.episodes));
  print_outcome_row("diverged", r.diverged, r.episodes,
                    rl::wilson_interval(r.diverged, r.episodes));
  std::printf(
      "%lld clouds answered (%lld with the safe command), %lld timed out; the nodes "
      "sent %lld safe commands in all\n",
      static_cast<long long>(r.clouds - r.timeouts), static_cast<long long>(r.safe_answers),
      static_cast<long long>(r.timeouts), static_cast<long long>(r.safe_commands));
  std::printf("%-22s %9s %9s %9s\n", "latency [us]", "p50", "p99", "max");
  const auto row = [](const char* name, const sil::StageLatency& s) {
    std::printf("%-22s %9.0f %9.0f %9.0f\n", name, s.p50, s.p99, s.max);
  };
  row("cloud to observation", r.observe);
  row("act", r.act);
  row("publish", r.publish);
  row("round trip", {r.round_trip.quantile(0.5), r.round_trip.quantile(0.99), r.round_trip.max()});
  std::printf("%.1f s simulated in %.1f s\n", r.simulated_s, r.wall_s);
}

void run(Options& o) {
  if (o.spec.node.empty()) o.spec.node = default_node();
  if (!o.replay.empty()) {
    o.spec.bag = o.replay;
    const sil::ReplayResult r = sil::replay_bag(o.spec);
    std::printf(
        "replayed %lld clouds of %s: %lld answers bitwise equal to the recording, "
        "%lld timed out\n",
        static_cast<long long>(r.clouds), o.replay.c_str(), static_cast<long long>(r.equal),
        static_cast<long long>(r.timeouts));
    if (r.equal != r.clouds) throw InputError("replay: the node's answers differ");
    return;
  }
  const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(o.scenario), o.overrides);
  Progress progress("usv sil");
  const sil::SilResult r = sil::run_sil(scenario, o.spec, [&](int done, int total) {
    progress.stage("episodes", static_cast<std::size_t>(done), static_cast<std::size_t>(total));
  });
  if (o.json) {
    print_json(r);
    return;
  }
  std::printf("usv_policy_node with %s on %s, seed %llu\n", o.spec.policy.c_str(),
              scenario.name.c_str(), static_cast<unsigned long long>(o.spec.seed));
  print_table(r);
}

}  // namespace

void add_sil_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sil",
      "software in the loop: the engine publishes each world's lidar as VLP-16 clouds and its "
      "pose as odometry in simulated time, a usv_policy_node per world answers, and the "
      "episodes are counted as usv eval counts them (docs/deployment.md#software-in-the-loop)");
  add_scenario_option(cmd, o->scenario);
  cmd->add_option("--policy", o->spec.policy, "policy file the nodes load")->required();
  add_episodes_option(cmd, o->spec.episodes, 100000, "episodes (episode e is usv eval's e)");
  add_seed_option(cmd, o->spec.seed);
  cmd->add_option("--worlds", o->spec.worlds, "worlds stepped at once, one node each")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--node", o->spec.node, "usv_policy_node executable (default: beside usv)");
  cmd->add_option("--master", o->spec.master,
                  "ROS master URI (default: a private master on a free loopback port)");
  cmd->add_option("--ros-home", o->spec.ros_home,
                  "folder for the master's and nodes' logs (default: a temporary one, removed)");
  cmd->add_option("--bag", o->spec.bag, "record every message of the run to this rosbag");
  cmd->add_option("--replay", o->replay,
                  "publish a recorded run's inputs to a new node and compare its answers");
  cmd->add_option("--command-timeout", o->spec.command_timeout_s,
                  "[s] wall time a node may take to answer a cloud")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  add_scenario_overrides(cmd, o->overrides);
  cmd->callback([o] { run(*o); });
}

}  // namespace usv::cli

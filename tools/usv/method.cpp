// --policy FILE | --algo dwa|vo|expert: the evaluated method as an rl::Controller.
#include "method.hpp"

#include "usvrl/planners/dwa.hpp"
#include "usvrl/planners/expert.hpp"
#include "usvrl/planners/vo.hpp"

#include <cstdio>

namespace usv::cli {

void add_method_options(CLI::App* command, MethodOptions& options) {
  CLI::Option* policy =
      command->add_option("--policy", options.policy, "policy file (.usvpol or .json)");
  CLI::Option* algo =
      command
          ->add_option(
              "--algo", options.algo,
              "a planner instead of a policy: dwa, vo (velocity obstacles with "
              "COLREGs, docs/vo.md), expert (the scripted expert, which knows the "
              "map: a reference, docs/demos.md) or expert-seen (the expert planning "
              "on the lidar returns seen so far, docs/demos.md#where-demonstrations-come-from)")
          ->check(CLI::IsMember({"dwa", "vo", "expert", "expert-seen"}));
  policy->excludes(algo);
  command
      ->add_option("--dwa-config", options.dwa_config,
                   "DWA settings: 'default' (scenarios/dwa/default.toml), 'traffic' (the "
                   "traffic's predicted motion, scenarios/dwa/traffic.toml) or a .toml file")
      ->needs(algo)
      ->capture_default_str();
  command
      ->add_option("--vo-config", options.vo_config,
                   "VO settings: 'default' (scenarios/vo/default.toml) or a .toml file")
      ->needs(algo)
      ->capture_default_str();
}

Method load_method(const MethodOptions& options, ScenarioSpec& scenario, int threads) {
  if (options.policy.empty() == options.algo.empty()) {
    throw CLI::ValidationError("--policy, --algo",
                               "give exactly one of --policy FILE and --algo dwa");
  }
  Method method;
  if (!options.policy.empty()) {
    method.name = "policy";
    // its own lidar; its size against the scenario's is the controller's to judge (a policy
    // without a target channel reads the observation's prefix, docs/traffic.md)
    method.policy = std::make_unique<rl::Policy>(rl::load_policy(options.policy));
    if (rl::adopt_policy_lidar(*method.policy, scenario)) {
      std::fprintf(stderr, "usv: %s senses with its own lidar (%zu rings, %d sectors, %g m)\n",
                   options.policy.c_str(), scenario.lidar.ring_elevations.size(),
                   scenario.lidar.sectors, scenario.lidar.max_range);
    }
    method.controller =
        std::make_unique<rl::PolicyController>(*method.policy, threads, options.policy);
    method.description = "policy " + options.policy + " (" +
                         std::to_string(method.policy->parameter_count()) +
                         " parameters, trained on " + method.policy->scenario + ")";
  } else if (options.algo == "expert") {
    method.name = "expert";
    method.controller = std::make_unique<rl::ExpertController>(scenario);
    method.description = "scripted expert (full map knowledge, docs/demos.md)";
  } else if (options.algo == "expert-seen") {
    method.name = "expert-seen";
    method.controller = std::make_unique<rl::ExpertController>(scenario, rl::ExpertView::kSeen);
    method.description = "view-limited scripted expert (the lidar returns seen so far)";
  } else if (options.algo == "vo") {
    const std::string path = rl::resolve_vo_path(options.vo_config);
    method.name = "vo";
    method.controller = std::make_unique<rl::VoPlanner>(scenario, rl::load_vo_file(path), threads);
    method.description = "vo planner (" + path + ", lidar and the traffic's target list)";
  } else {
    const std::string path = rl::resolve_dwa_path(options.dwa_config);
    const rl::DwaSettings settings = rl::load_dwa_file(path);
    method.name = options.algo;
    method.controller = std::make_unique<rl::DwaPlanner>(scenario, settings, threads);
    method.description =
        "dwa planner (" + path +
        (settings.traffic.predict ? ", lidar and the traffic's target list)" : ", lidar only)");
  }
  return method;
}

}  // namespace usv::cli

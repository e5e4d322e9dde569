// --policy FILE | --algo dwa: the evaluated method as an rl::Controller.
#include "method.hpp"

#include "usvrl/planners/dwa.hpp"

namespace usv::cli {

void add_method_options(CLI::App* command, MethodOptions& options) {
  CLI::Option* policy =
      command->add_option("--policy", options.policy, "policy file (.usvpol or .json)");
  CLI::Option* algo =
      command->add_option("--algo", options.algo, "a planner instead of a policy: dwa")
          ->check(CLI::IsMember({"dwa"}));
  policy->excludes(algo);
  command
      ->add_option("--dwa-config", options.dwa_config,
                   "DWA settings: 'default' (scenarios/dwa/default.toml) or a .toml file")
      ->needs(algo)
      ->capture_default_str();
}

Method load_method(const MethodOptions& options, const ScenarioSpec& scenario, int threads) {
  if (options.policy.empty() == options.algo.empty()) {
    throw CLI::ValidationError("--policy, --algo",
                               "give exactly one of --policy FILE and --algo dwa");
  }
  Method method;
  if (!options.policy.empty()) {
    method.name = "policy";
    method.policy = std::make_unique<rl::Policy>(rl::load_policy(options.policy));
    method.controller =
        std::make_unique<rl::PolicyController>(*method.policy, threads, options.policy);
    method.description = "policy " + options.policy + " (" +
                         std::to_string(method.policy->parameter_count()) +
                         " parameters, trained on " + method.policy->scenario + ")";
  } else {
    const std::string path = rl::resolve_dwa_path(options.dwa_config);
    method.name = options.algo;
    method.controller =
        std::make_unique<rl::DwaPlanner>(scenario, rl::load_dwa_file(path), threads);
    method.description = "dwa planner (" + path + ", lidar only)";
  }
  return method;
}

}  // namespace usv::cli

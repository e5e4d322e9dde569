#pragma once
// The method a command evaluates, chosen as `--policy FILE`, `--algo dwa [--dwa-config F]` or
// `--algo vo [--vo-config F]` (or the expert): usv eval and usv sweep (and the report) drive
// every one through one rl::Controller.

#include "usvrl/policy/controller.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/scenario.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace usv::cli {

struct MethodOptions {
  std::string policy;  // a policy file, or
  std::string algo;    // a planner: "dwa", "vo" or "expert"
  std::string dwa_config = "default";
  std::string vo_config = "default";
};

/// Registers --policy, --algo, --dwa-config and --vo-config on `command`.
void add_method_options(CLI::App* command, MethodOptions& options);

struct Method {
  std::string name;                    // "policy" or the planner's name (JSON "method")
  std::string description;             // one line for table headers
  std::unique_ptr<rl::Policy> policy;  // set for a policy; the controller refers to it
  std::unique_ptr<rl::Controller> controller;
};

/// Loads the chosen method for `scenario`; InputError (or CLI::ValidationError when neither or
/// both are given) on bad input. A policy brings its own lidar into `scenario`
/// (rl::adopt_policy_lidar).
Method load_method(const MethodOptions& options, ScenarioSpec& scenario, int threads);

}  // namespace usv::cli

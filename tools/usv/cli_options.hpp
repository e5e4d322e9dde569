#pragma once
// Options that several subcommands take in the same form (eval, sweep, report, train, demos,
// view, teleop, scenario, bench): one definition each, so their names, checks and defaults in
// --help agree (docs/cli.md).

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace usv::cli {

/// --scenario NAME|FILE (scenarios/<name>.toml or a path), default shown.
inline CLI::Option* add_scenario_option(CLI::App* command, std::string& scenario,
                                        const std::string& help = "scenario name or file") {
  return command->add_option("--scenario", scenario, help)->capture_default_str();
}

/// --seed N, default shown.
inline CLI::Option* add_seed_option(CLI::App* command, std::uint64_t& seed,
                                    const std::string& help = "environment seed") {
  return command->add_option("--seed", seed, help)->capture_default_str();
}

/// --threads N in [1, 256], default shown.
inline CLI::Option* add_threads_option(CLI::App* command, int& threads,
                                       const std::string& help = "threads") {
  return command->add_option("--threads", threads, help)
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

/// --episodes N in [1, max], default shown.
inline CLI::Option* add_episodes_option(CLI::App* command, int& episodes, int max,
                                        const std::string& help) {
  return command->add_option("--episodes", episodes, help)
      ->check(CLI::Range(1, max))
      ->capture_default_str();
}

/// --out PATH, required.
inline CLI::Option* add_out_option(CLI::App* command, std::string& out,
                                   const std::string& help = "output folder") {
  return command->add_option("--out", out, help)->required();
}

}  // namespace usv::cli

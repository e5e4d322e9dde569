// usv policy info: what a policy file holds (docs/policy-format.md).
#include "cli_support.hpp"
#include "commands.hpp"
#include "usvrl/policy/policy_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace usv::cli {

void add_policy_command(CLI::App& app) {
  CLI::App* policy = app.add_subcommand("policy", "policy files (docs/policy-format.md)");
  policy->require_subcommand(1);
  struct Options {
    std::string file;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* info =
      policy->add_subcommand("info", "validate a policy file and print its dimensions");
  info->add_option("--policy", options->file, "policy file (.usvpol or .json)")->required();
  info->add_flag("--json", options->json, "print JSON");
  info->callback([options] {
    const rl::Policy p = rl::load_policy(options->file);
    std::vector<int> sizes = p.spec.sizes;
    const std::string output = p.spec.output == rl::OutputActivation::kTanh ? "tanh" : "linear";
    if (options->json) {
      print_json(
          {{"file", options->file},
           {"obs_dim", p.obs_dim()},
           {"action_dim", p.action_dim()},
           {"layer_sizes", sizes},
           {"hidden_activation", "relu"},
           {"output_activation", output},
           {"parameters", p.parameter_count()},
           {"normalizer", p.normalizer.enabled},
           {"log_std", std::vector<float>(p.log_std.data(), p.log_std.data() + p.log_std.size())},
           {"scenario", p.scenario},
           {"observation_layout", p.observation_layout},
           {"observation_contract", p.contract.present}});
      return;
    }
    std::string shape;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      shape += (i ? " -> " : "") + std::to_string(sizes[i]);
    }
    std::printf("%s: valid policy\n", options->file.c_str());
    std::printf("  actor        %s (ReLU hidden, %s output)\n", shape.c_str(), output.c_str());
    std::printf("  parameters   %lld\n", static_cast<long long>(p.parameter_count()));
    std::printf("  obs_dim      %d, action_dim %d\n", p.obs_dim(), p.action_dim());
    std::printf("  normalizer   %s\n", p.normalizer.enabled ? "enabled" : "disabled");
    std::printf("  std          %.4f %.4f\n", std::exp(p.log_std[0]), std::exp(p.log_std[1]));
    std::printf("  scenario     %s\n", p.scenario.c_str());
    std::printf("  observation  %s\n", p.observation_layout.c_str());
    if (p.contract.present) {
      // docs/policy-format.md#observation-contract: what libusvpolicy builds observations from
      std::string rings;
      for (const double e : p.contract.ring_elevations) {
        rings += (rings.empty() ? "" : ", ") + std::to_string(std::lround(e * 180 / kPi));
      }
      std::printf(
          "  contract     rings %s deg, %d sectors of %d beams, max range %g m, period %g s\n",
          rings.c_str(), p.contract.sectors, p.contract.beams, p.contract.max_range,
          p.contract.action_period);
    } else {
      std::printf("  contract     none (version 1: libusvpolicy can act but not observe)\n");
    }
  });
}

}  // namespace usv::cli

// usv export --onnx FILE --policy P: the actor as an ONNX model (rl/deploy/onnx,
// docs/deployment.md#onnx). Built when ONNX (libonnx-dev) is found.
#include "commands.hpp"
#include "onnx_export.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void add_export_command(CLI::App& app) {
  struct Options {
    std::string onnx, policy;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "export", "write a policy's actor, with its observation normalisation, as an ONNX model");
  cmd->add_option("--onnx", o->onnx, "ONNX file to write")->required();
  cmd->add_option("--policy", o->policy, "policy file (.usvpol or .json)")->required();
  cmd->callback([o] {
    const rl::Policy policy = rl::load_policy(o->policy);
    rl::export_onnx(policy, o->onnx);
    std::printf(
        "wrote %s (opset %d, %lld parameters, input observation [batch x %d], output "
        "action [batch x %d])\n",
        o->onnx.c_str(), rl::kOnnxOpset, static_cast<long long>(policy.parameter_count()),
        policy.obs_dim(), policy.action_dim());
  });
}

}  // namespace usv::cli

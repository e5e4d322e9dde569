// The deployment path end to end: `usv train --curriculum paper` (short), `cmake --install`, the
// example C program built out of tree against the install (pkg-config and find_package), and
// its actions on the env's observations equal to `usv eval`'s (Policy::act) bit for bit.
#include "support/scenes.hpp"
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"
#include "usvrl/policy/policy_file.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace usv::test {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 0) << command << "\n" << output;
  return output;
}

TEST(OutOfTree, InstalledLibraryActsAsUsvEval) {
  const usv::test::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  // USV_DEPLOY_POLICY names a policy to check instead, e.g. the full `usv train --curriculum
  // paper` run's (docs/deployment.md); CI trains a short curriculum
  std::string policy_path = (dir / "run" / "policy.usvpol").string();
  if (const char* given = std::getenv("USV_DEPLOY_POLICY")) {
    policy_path = given;
  } else {
    const CommandResult train =
        usv("train --curriculum paper --algo ppo --phase-steps 3000,3000 --worlds 30 --seed 4 "
            "--quiet --out " +
            (dir / "run").string());
    ASSERT_EQ(train.exit_code, 0) << train.output;
  }
  const rl::Policy policy = rl::load_policy(policy_path);
  ASSERT_TRUE(policy.contract.present);
  const CommandResult info = usv("policy info --policy " + policy_path);
  EXPECT_NE(info.output.find("contract     rings 1, -7, -15 deg, 30 sectors of 180 beams"),
            std::string::npos)
      << info.output;

  run(std::string("bash ") + USV_DEPLOY_SCRIPT + " " + std::getenv("USV_BINARY_DIR") + " " +
      USV_DEPLOY_EXAMPLE + " " + (dir / "work").string());

  // observations of the curriculum's last scenario, acting as usv eval does
  const ScenarioSpec scene = scenario(policy.scenario);
  EnvConfig config;
  config.num_worlds = 24;
  config.seed = 9;
  BatchEnv env(scene, config);
  env.reset();
  const int d = env.obs_dim(), worlds = env.num_worlds(), steps = 25;
  std::vector<float> observations, expected;
  std::vector<float> actions(2 * worlds);
  for (int t = 0; t < steps; ++t) {
    observations.insert(observations.end(), env.observations(),
                        env.observations() + static_cast<std::size_t>(worlds) * d);
    policy.act(env.observations(), worlds, actions.data(), 2);  // evaluate_policy's call
    expected.insert(expected.end(), actions.begin(), actions.end());
    env.step(actions.data());
  }
  const fs::path obs_file = dir / "observations.f32";
  std::ofstream(obs_file, std::ios::binary)
      .write(reinterpret_cast<const char*>(observations.data()),
             static_cast<std::streamsize>(observations.size() * sizeof(float)));

  for (const std::string build : {"pc", "cmake"}) {
    const fs::path out = dir / ("actions_" + build + ".f32");
    const std::string printed = run((dir / "work" / build / "policy_client").string() + " " +
                                    policy_path + " " + obs_file.string() + " " + out.string());
    EXPECT_NE(printed.find("scenario " + policy.scenario), std::string::npos) << printed;
    EXPECT_NE(printed.find("acted on " + std::to_string(steps * worlds)), std::string::npos);
    EXPECT_NE(printed.find("buoy ahead: push"), std::string::npos) << printed;
    std::ifstream in(out, std::ios::binary);
    std::vector<float> got(expected.size() + 1);
    in.read(reinterpret_cast<char*>(got.data()),
            static_cast<std::streamsize>(got.size() * sizeof(float)));
    ASSERT_EQ(in.gcount(), static_cast<std::streamsize>(expected.size() * sizeof(float)));
    EXPECT_EQ(std::memcmp(got.data(), expected.data(), expected.size() * sizeof(float)), 0)
        << build << ": the installed library's actions differ from Policy::act's";
  }
}

}  // namespace
}  // namespace usv::test

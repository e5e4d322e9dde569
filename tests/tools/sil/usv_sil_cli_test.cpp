// Tests `usv sil`: a short software-in-the-loop run through the real usv_policy_node reaches its
// goals as `usv eval` does on the same episodes, and a recorded run replays through a new node
// with every answer bitwise the recorded one.
#include "deploy/deploy_support.hpp"
#include "support/usv_cli.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

namespace usv::test {
namespace {

// Phase 1 without its buoys: open water, Level I waves, where a goal seeker reaches any goal.
std::string open_water_text() {
  std::ifstream in(std::string(USV_SCENARIO_DIR) + "/phase1.toml");
  std::string line, text;
  bool buoy = false;
  while (std::getline(in, line)) {
    if (line.rfind("[[buoy]]", 0) == 0) buoy = true;
    if (line.empty()) buoy = false;
    if (line.rfind("vessel = ", 0) == 0) {
      line.assign("vessel = \"").append(USV_DEFAULT_VESSEL).append("\"");
    }
    if (!buoy) text += line + "\n";
  }
  return text;
}

// An actor that steers for the goal at full push: turn = tanh(4 theta / pi) from the bearing
// entry, push from a constant unit. Every other weight is zero and the observation is unscaled.
rl::Policy goal_seeker(const ScenarioSpec& s) {
  rl::Policy p = spread_policy(s, 1);
  for (rl::PolicyLayer& l : p.layers) {
    l.weight.setZero();
    l.bias.setZero();
  }
  p.normalizer.enabled = false;
  p.layers[0].weight(0, 1) = 1;   // relu(theta / pi)
  p.layers[0].weight(1, 1) = -1;  // relu(-theta / pi)
  p.layers[0].bias(2) = 1;        // 1
  for (std::size_t i = 1; i + 1 < p.layers.size(); ++i) {
    for (int k = 0; k < 3; ++k) p.layers[i].weight(k, k) = 1;
  }
  rl::PolicyLayer& out = p.layers.back();
  out.weight(0, 2) = 3;
  out.weight(1, 0) = 4;
  out.weight(1, 1) = -4;
  return p;
}

// The JSON object of a --json run: its last line.
nlohmann::json json_of(const CommandResult& r) {
  std::string text = r.output;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return nlohmann::json::parse(text.substr(text.rfind('\n') + 1));
}

TEST(UsvSil, ReachesTheGoalsAsUsvEvalDoesAndReplaysBitwise) {
  const fs::path dir = deploy_scratch("sil_cli");
  const std::string scene = (dir / "open_water.toml").string();
  std::ofstream(scene) << open_water_text();
  ScenarioSpec s = load_scenario_file(scene);
  const std::string policy = (dir / "seeker.usvpol").string();
  rl::save_policy(goal_seeker(s), policy);
  const std::string common =
      " --scenario " + scene + " --policy " + policy + " --episodes 4 --seed 3 --json";

  const CommandResult eval = usv("eval" + common, false);
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const std::string bag = (dir / "run.bag").string();
  const CommandResult sil = usv("sil" + common + " --worlds 2 --bag " + bag, false);
  ASSERT_EQ(sil.exit_code, 0) << sil.output;
  const nlohmann::json e = json_of(eval), r = json_of(sil);
  EXPECT_EQ(e["success"], 4);
  EXPECT_EQ(r["episodes"], 4);
  EXPECT_EQ(r["success"], e["success"]) << sil.output;
  // the same episodes (starts and goals): as long, to a few physics steps each
  const double eval_s = e["mean_steps"].get<double>() * 0.1;
  EXPECT_NEAR(r["mean_episode_s"].get<double>(), eval_s, 0.03 * eval_s);
  EXPECT_EQ(r["timeouts"], 0);
  EXPECT_EQ(r["safe_answers"], 0);
  EXPECT_GT(r["clouds"].get<int>(), 4 * 20);  // 10 Hz over episodes of several seconds
  EXPECT_GT(r["latency_us"]["act"]["p50"].get<double>(), 0.0);
  EXPECT_GE(r["latency_us"]["round_trip"]["p99"].get<double>(),
            r["latency_us"]["act"]["p50"].get<double>());

  // world 0's recording through a new node: every answer as recorded
  const CommandResult replay = usv("sil --replay " + bag + " --policy " + policy);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("answers bitwise equal to the recording, 0 timed out"),
            std::string::npos)
      << replay.output;
  fs::remove_all(dir);
}

TEST(UsvSil, RefusesWhatItCannotRun) {
  const fs::path dir = deploy_scratch("sil_refuse");
  const std::string policy = (dir / "p.usvpol").string();
  rl::save_policy(spread_policy(scenario("phase1"), 2), policy);
  const CommandResult missing = usv("sil --scenario phase1 --policy " + (dir / "none").string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("--policy " + (dir / "none").string() + ": no such file"),
            std::string::npos)
      << missing.output;
  // a lidar ring the VLP-16 does not have
  const CommandResult ring =
      usv("sil --scenario phase1 --policy " + policy + " --set 'lidar.rings_deg = [0.0]'");
  EXPECT_NE(ring.exit_code, 0);
  EXPECT_NE(ring.output.find("is not one of the VLP-16's"), std::string::npos) << ring.output;
  // a node that refuses the policy: its reason, from its log
  ScenarioSpec traffic = scenario("phase1");
  traffic.observation.targets.count = 2;
  const std::string traffic_policy = (dir / "traffic.usvpol").string();
  rl::save_policy(spread_policy(traffic, 2), traffic_policy);
  const CommandResult refused =
      usv("sil --scenario phase1 --episodes 1 --policy " + traffic_policy);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("exited with status 2"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("a traffic policy"), std::string::npos) << refused.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace usv::test

// Tests `usv teleop` and `usv view` end to end in a real X window (the test's own Xvfb when
// DISPLAY is unset, support/virtual_display.hpp): a key script drives an episode into the goal, the
// saved file loads with the learner's loader with the actions the keys ramp to, a second session
// appends, the file trains `usv train --algo ppo-demo`, and the viewer replays it exactly.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"
#include "support/virtual_display.hpp"
#include "usvrl/demos/demos.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using usv::test::CommandResult;
using usv::test::usv;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

// Phase 1, seed 1: full push from the start, a 0.3 s touch of starboard helm at 2 s to clear
// the buoy, into the goal (64 steps); the push is released at 7 s, so the next episode idles
// until q at 25 s, incomplete.
constexpr const char* kDriveToGoal =
    "# usv teleop key script: <sim_time_s> <key> down|up\n"
    "0.0 up down\n"
    "2.0 right down\n"
    "2.3 right up\n"
    "7.0 up up\n"
    "25 q down\n";

TEST(TeleopCli, ScriptedEpisodeIsSavedAppendedTrainedAndReplayed) {
  USV_REQUIRE_DISPLAY();
  const usv::test::ScratchDir dir;
  const std::string demos = dir.file("demos.json"), script = dir.file("keys.txt");
  write(script, kDriveToGoal);
  CommandResult r = usv("teleop --scenario phase1 --out " + demos + " --script " + script +
                        " --screenshot " + dir.file("teleop.png") + " --screenshot-at 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 1: 1 episodes saved, 0 not kept, 1 incomplete discarded"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(is_png(dir.file("teleop.png")));

  // the learner's loader takes the file; the actions are the keys' ramps
  usv::rl::DemoSet set = usv::rl::load_demos(demos, 94);
  ASSERT_EQ(set.episodes.size(), 1u);
  const usv::rl::DemoEpisode& e = set.episodes[0];
  EXPECT_EQ(set.scenario, "phase1");
  EXPECT_EQ(e.outcome, usv::rl::DemoOutcome::kSuccess);
  EXPECT_EQ(e.seed, 1u);
  EXPECT_EQ(e.episode, 1u);
  ASSERT_GT(e.steps(), 30);
  ASSERT_LT(e.steps(), 200);
  for (int k = 0; k < e.steps(); ++k) {
    // up held from 0 s: push = min(1, 0.2 (k + 1)), stored as 2 push - 1
    EXPECT_NEAR(e.actions[2 * k], 2 * std::min(1.0, 0.2 * (k + 1)) - 1, 1e-5) << "step " << k;
    // right held for the actions at 2.0, 2.1 and 2.2 s, ramping 0.25 a step, then recentring
    const double turn = k == 20 ? -0.25 : k == 21 ? -0.5 : k == 22 ? -0.75 : k == 23 ? -0.25 : 0;
    EXPECT_NEAR(e.actions[2 * k + 1], turn, 1e-5) << "step " << k;
  }
  EXPECT_EQ(e.dones.back(), 1);

  // a second session appends under the next seed; quitting mid-episode keeps what was saved
  write(script, "0 up down\n21 q down\n");  // every episode ends within 200 steps (20 s)
  r = usv("teleop --scenario phase1 --out " + demos + " --script " + script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 2:"), std::string::npos) << r.output;
  set = usv::rl::load_demos(demos, 94);
  ASSERT_GE(set.episodes.size(), 2u);
  EXPECT_EQ(set.episodes[0].steps(), e.steps());
  EXPECT_EQ(set.episodes[1].seed, 2u);

  // the file trains the demonstration-enhanced PPO
  r = usv("train --algo ppo-demo --scenario phase1 --demos " + demos +
          " --steps 3000 --quiet --out " + dir.file("train"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(dir.file("train/policy.usvpol")));

  // the viewer replays the demos exactly and drives the policy
  write(script, "1000 q down\n");
  r = usv("view --demos " + demos + " --fast --script " + script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("viewed " + std::to_string(set.episodes.size()) + " episodes"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("0 replays left their recording"), std::string::npos) << r.output;
  r = usv("view --policy " + dir.file("train/policy.usvpol") + " --fast --episodes 1 --script " +
          script + " --screenshot " + dir.file("view.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("viewed 1 episodes"), std::string::npos) << r.output;
  EXPECT_TRUE(is_png(dir.file("view.png")));
}

TEST(TeleopCli, BadInputIsRefusedWithFileAndLine) {
  const usv::test::ScratchDir dir;
  const std::string script = dir.file("keys.txt");
  write(script, "0 up down\n1 jump down\n");
  CommandResult r = usv("teleop --out " + dir.file("d.json") + " --script " + script);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(script + ":2: key: unknown key \"jump\""), std::string::npos) << r.output;
  write(script, "0 up down\n");
  r = usv("teleop --out " + dir.file("d.json") + " --script " + script);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("the script never quits"), std::string::npos) << r.output;
  write(dir.file("bad.json"), "{\"format\": \"usv-demos\"}");
  r = usv("teleop --out " + dir.file("bad.json") + " --script " + script);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
  EXPECT_NE(usv("view --scenario phase1").exit_code, 0);  // neither --policy nor --demos
  EXPECT_FALSE(std::filesystem::exists(dir.file("d.json")));
}

}  // namespace

// Crash safety (docs/reliability.md#crash-safety): `usv train`, `usv demos generate` and `usv
// teleop` are killed with SIGKILL at random points and inside their atomic file writes, then
// run again. Every file they leave is whole (the checkpoint's checksum holds, the policy and the
// demo sets load), every resume succeeds, and metrics.csv ends with each update's row once.
#include "support/kill_points.hpp"
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"
#include "support/virtual_display.hpp"
#include "usvrl/demos/demos.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/error.hpp"
#include "usv/fnv.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using usv::test::Ending;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A checkpoint is whole when its magic and its FNV-1a 64 trailer (docs/learner.md) hold.
bool checkpoint_is_whole(const std::string& path) {
  const std::string bytes = slurp(path);
  if (bytes.size() < 16 || bytes.compare(0, 8, "USVCKPT1") != 0) return false;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  return stored == usv::fnv1a(bytes.data(), bytes.size() - 8);
}

// The env_steps of each metrics.csv row; fails on a partial row (other column count, or a last
// line without its newline) or a row whose env_steps does not increase (a duplicate).
std::vector<long long> metrics_steps(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string header, line;
  std::getline(in, header);
  const auto columns = std::count(header.begin(), header.end(), ',');
  std::vector<long long> steps;
  const std::string text = slurp(path);
  EXPECT_TRUE(text.empty() || text.back() == '\n') << path << ": last row cut";
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << path << ": " << line;
    steps.push_back(std::stoll(line.substr(0, line.find(','))));
    if (steps.size() > 1) {
      EXPECT_GT(steps.back(), steps[steps.size() - 2]) << path;
    }
  }
  return steps;
}

// A PPO profile of the paper's keys with 2 epochs, so an update takes milliseconds.
std::string quick_profile(const usv::test::ScratchDir& dir) {
  std::string text = slurp(USV_SCENARIO_DIR "/ppo/paper.toml");
  const std::string from = "epochs = 80";
  text.replace(text.find(from), from.size(), "epochs = 2");
  const std::string path = dir.file("quick.toml");
  std::ofstream(path) << text;
  return path;
}

// Kills alternate between a random delay and the inside of a write of `file`: the first, or
// with `writes` = 2 the first or the second by turns.
Ending kill_somewhere(pid_t pid, int kill, std::mt19937& rng, const std::string& file,
                      int max_delay_ms, int writes) {
  if (kill % 2 == 1) return usv::test::kill_in_write(pid, file, 1 + (kill / 2) % writes);
  return usv::test::kill_after(
      pid,
      std::chrono::microseconds(std::uniform_int_distribution<int>(1, max_delay_ms)(rng) * 1000));
}

TEST(CrashSafety, TrainSurvivesKillsAnywhereIncludingCheckpointWrites) {
  const usv::test::ScratchDir dir;
  const std::string out = dir.file("run"), log = dir.file("train.log");
  constexpr int kUpdates = 6;
  const std::vector<std::string> train{"train",
                                       "--scenario",
                                       "phase1",
                                       "--steps",
                                       std::to_string(3000 * kUpdates),
                                       "--worlds",
                                       "30",
                                       "--threads",
                                       "1",
                                       "--profile",
                                       quick_profile(dir),
                                       "--checkpoint-every",
                                       "1",
                                       "--quiet",
                                       "--out",
                                       out};
  std::vector<std::string> resume = train;
  resume.push_back("--resume");
  const std::string checkpoint = out + "/checkpoint.usvckpt", metrics = out + "/metrics.csv";
  const std::string policy = out + "/policy.usvpol";

  std::mt19937 rng(16);
  int kills = 0, in_write = 0, finished = 0;
  // A life whose delay outlasts the run (a resume near the end takes well under a second) lands
  // no kill, so the cap leaves room (runs stuck at 23 kills were a kill inside a write watching
  // the folder of a fresh run before it existed: kill_in_write now makes the folder). The
  // delays reach 0.7 s: a whole 6-update run takes about 1.4 s since the rollout's inference
  // runs in blocks (1.2 s delays landed only 19-23 kills in 120 lives)
  for (int life = 0; kills < 24 || in_write < 3; ++life) {
    ASSERT_LT(life, 120) << "too few kills landed: " << kills << " kills, " << in_write
                         << " inside a checkpoint write\n"
                         << slurp(log);
    if (life == 8) {
      // a kill in the middle of a row's write leaves it cut; the resume must drop it
      std::ofstream(metrics, std::ios::app) << "12345,0.5,3";
    }
    // --resume also starts a run that has no checkpoint yet from the beginning; a run killed
    // before it wrote anything (no metrics.csv) is started again without it
    const pid_t pid = usv::test::spawn_usv(fs::exists(metrics) ? resume : train, log);
    const Ending e = kill_somewhere(pid, kills, rng, checkpoint, 700, 2);
    if (e.killed) {
      ++kills;
      in_write += e.in_write;
    } else {
      ASSERT_EQ(e.exit_code, 0) << "life " << life << " failed:\n" << slurp(log);
    }
    // whatever the kill interrupted, the files in place are whole
    if (fs::exists(checkpoint)) {
      ASSERT_TRUE(checkpoint_is_whole(checkpoint)) << "life " << life;
    }
    if (fs::exists(policy)) {
      EXPECT_NO_THROW(usv::rl::load_policy(policy)) << "life " << life;
    }
    if (!e.killed) {
      // a finished run: its rows are whole and once each; then more kills on a fresh run
      ASSERT_EQ(metrics_steps(metrics).size(), static_cast<std::size_t>(kUpdates));
      ++finished;
      fs::remove_all(out);
    }
  }
  // the last resume runs to the end
  const pid_t pid = usv::test::spawn_usv(resume, log);
  ASSERT_EQ(usv::test::wait_exit(pid), 0) << slurp(log);
  ASSERT_TRUE(checkpoint_is_whole(checkpoint));
  EXPECT_NO_THROW(usv::rl::load_policy(policy));
  const std::vector<long long> steps = metrics_steps(metrics);
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(kUpdates)) << slurp(metrics);
  EXPECT_EQ(steps.back(), 3000LL * kUpdates);
  EXPECT_GE(kills, 20);
  EXPECT_GE(in_write, 3);
  std::printf("usv train: %d kills (%d inside a checkpoint write), %d runs finished\n", kills,
              in_write, finished);
}

TEST(CrashSafety, DemosGenerateLeavesNoHalfFile) {
  const usv::test::ScratchDir dir;
  const std::string out = dir.file("expert.usvdemo"), log = dir.file("demos.log");
  const std::vector<std::string> generate{"demos", "generate", "--scenario", "phase1", "--episodes",
                                          "20",    "--seed",   "5",          "--out",  out};
  std::mt19937 rng(17);
  int kills = 0, in_write = 0;
  for (int life = 0; kills < 10 || in_write < 2; ++life) {
    ASSERT_LT(life, 60) << kills << " kills, " << in_write << " inside the write";
    const pid_t pid = usv::test::spawn_usv(generate, log);
    const Ending e = kill_somewhere(pid, kills, rng, out, 300, 1);
    if (e.killed) {
      ++kills;
      in_write += e.in_write;
    } else {
      ASSERT_EQ(e.exit_code, 0) << slurp(log);
    }
    // no file, or the whole set
    if (fs::exists(out)) {
      ASSERT_EQ(usv::rl::load_demos(out).episodes.size(), 20u);
    }
  }
  ASSERT_EQ(usv::test::wait_exit(usv::test::spawn_usv(generate, log)), 0) << slurp(log);
  EXPECT_EQ(usv::rl::load_demos(out).episodes.size(), 20u);
  // the kills inside the write left temporaries of dead processes: the last write removed them
  for (const std::string& name : dir.entries()) {
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
  }
  std::printf("usv demos generate: %d kills (%d inside the write)\n", kills, in_write);
}

TEST(CrashSafety, TeleopDemoFileKeepsEverySavedEpisode) {
  USV_REQUIRE_DISPLAY();
  const usv::test::ScratchDir dir;
  const std::string out = dir.file("teleop.usvdemo"), script = dir.file("keys.txt");
  const std::string log = dir.file("teleop.log");
  // full push until q at 20 s: an episode ends (goal, collision or time) and is saved every
  // 8 s or so; a session renders every step, so it is kept short
  std::ofstream(script) << "0 up down\n20 q down\n";
  const std::vector<std::string> teleop{"teleop", "--scenario", "phase1", "--out",
                                        out,      "--script",   script};
  std::mt19937 rng(18);
  int kills = 0, in_write = 0;
  std::size_t episodes = 0;
  for (int life = 0; kills < 6 || in_write < 2; ++life) {
    ASSERT_LT(life, 30) << kills << " kills, " << in_write << " inside the write";
    const pid_t pid = usv::test::spawn_usv(teleop, log);
    const Ending e = kill_somewhere(pid, kills, rng, out, 3000, 1);
    if (e.killed) {
      ++kills;
      in_write += e.in_write;
    } else {
      ASSERT_EQ(e.exit_code, 0) << slurp(log);
    }
    if (!fs::exists(out)) continue;
    // the file loads, and no session loses what an earlier one saved
    const std::size_t now = usv::rl::load_demos(out).episodes.size();
    EXPECT_GE(now, episodes) << "life " << life;
    episodes = now;
  }
  ASSERT_EQ(usv::test::wait_exit(usv::test::spawn_usv(teleop, log)), 0) << slurp(log);
  EXPECT_GT(usv::rl::load_demos(out).episodes.size(), episodes);
  std::printf("usv teleop: %d kills (%d inside a write)\n", kills, in_write);
}

}  // namespace

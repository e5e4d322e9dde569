// Tests engine/src/sensors/obstacle_memory.cpp and the env's memory channel: a return is read in
// the body frame wherever the boat turns or goes, forgotten after its age and when it leaves the
// grid, and a world behind the lidar's fan is remembered, bitwise alike for any thread count.
#include "sensors/obstacle_memory.hpp"

#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::detail {
namespace {

// One return at 5 m of the phase-1 lidar's beam 5 deg to port of the bow (in the middle of sector
// 18 of 36, [0, 10) deg, whatever the 0.5 m cells round), and a memory of 15 m, 2 s.
struct Bench {
  LidarModel lidar = compile_lidar(test::scenario("phase1").lidar);
  LidarScan scan = make_scan(lidar);
  MemoryModel memory;
  std::vector<std::uint16_t> stamp;
  std::int32_t centre[2] = {0, 0};
  explicit Bench(double age = 2.0) {
    MemorySpec spec;
    spec.sectors = 36, spec.range = 15, spec.age = age, spec.cell = 0.5;
    memory = compile_memory(spec, 0.1);
    stamp.assign(static_cast<std::size_t>(memory.side) * memory.side, 0);
    const int beam = lidar.beams / 2 + 4;  // beams / 2 is the first beam left of the bow
    scan.ranges[beam] = 5;
    scan.window_first = {beam};
    scan.window_last = {beam};
  }
  MemoryView view() { return {stamp.data(), centre}; }
  void see(Real x, Real y, Real psi, int step) {
    memory_insert(memory, lidar, scan, scan.ranges.data(), x, y, psi, step, view());
  }
  std::vector<Real> read(Real x, Real y, Real psi, int step) {
    memory_follow(memory, view(), x, y);
    std::vector<Real> sectors(memory.sectors);
    memory_pool(memory, view(), x, y, psi, step, sectors.data());
    return sectors;
  }
};

// The sectors closer than the memory's range.
std::vector<int> remembered(const std::vector<Real>& sectors, Real range) {
  std::vector<int> k;
  for (int i = 0; i < static_cast<int>(sectors.size()); ++i) {
    if (sectors[i] < range) k.push_back(i);
  }
  return k;
}

TEST(ObstacleMemory, AReturnIsReadInTheBodyFrameAheadAndAstern) {
  for (const Real x0 : {Real(10.2), Real(-3.1)}) {  // both signs of the cell indices
    Bench b;
    const Real y0 = x0 < 0 ? Real(-7.7) : Real(10.3);
    memory_clear(b.memory, b.view(), x0, y0);
    b.see(x0, y0, 0, 0);
    const std::vector<Real> ahead = b.read(x0, y0, 0, 0);
    ASSERT_EQ(remembered(ahead, 15), std::vector<int>{18});
    EXPECT_NEAR(ahead[18], 5, 0.5);
    // turned about: the same return now 175 deg to starboard, where a 180 deg fan sees nothing
    const std::vector<Real> astern = b.read(x0, y0, Real(kPi), 5);
    ASSERT_EQ(remembered(astern, 15), std::vector<int>{0});
    EXPECT_NEAR(astern[0], 5, 0.5);
  }
}

TEST(ObstacleMemory, ReturnsAreForgottenAfterTheirAge) {
  Bench b;  // 2 s at 0.1 s a step: 20 steps
  memory_clear(b.memory, b.view(), 1, 1);
  b.see(1, 1, 0, 3);
  EXPECT_EQ(remembered(b.read(1, 1, 0, 23), 15).size(), 1u);
  EXPECT_TRUE(remembered(b.read(1, 1, 0, 24), 15).empty());
  Bench now(0.0);  // age 0: this step's returns only, the memory cleared every step
  memory_clear(now.memory, now.view(), 1, 1);
  now.see(1, 1, 0, 3);
  EXPECT_EQ(remembered(now.read(1, 1, 0, 3), 15).size(), 1u);
  EXPECT_TRUE(remembered(now.read(1, 1, 0, 4), 15).empty());
}

TEST(ObstacleMemory, TheGridFollowsTheBoatAndKeepsReturnsInPlace) {
  Bench b(1000.0);
  memory_clear(b.memory, b.view(), 0, 0);
  b.see(0, 0, 0, 0);  // a return at (5, 0)
  // along x and y by many cells: the return stays 5 m east of the start while within range
  for (int k = 1; k <= 100; ++k) {
    const Real x = Real(0.3) * k, y = Real(-0.17) * k;
    const std::vector<Real> s = b.read(x, y, 0, k);
    const Real expected = std::hypot(5 - x, y);
    const std::vector<int> near = remembered(s, 15);
    if (expected < Real(14.5)) {
      ASSERT_EQ(near.size(), 1u) << "step " << k;
      EXPECT_NEAR(s[near[0]], expected, 0.4) << "step " << k;
    } else if (expected > Real(15.5)) {
      EXPECT_TRUE(near.empty()) << "step " << k;
    }
  }
  // out of the grid, then back: the cell was cleared when it left, as a jump clears all
  EXPECT_TRUE(remembered(b.read(0, 0, 0, 101), 15).empty());
  b.see(0, 0, 0, 102);
  EXPECT_EQ(remembered(b.read(0, 0, 0, 102), 15).size(), 1u);
  EXPECT_TRUE(remembered(b.read(500, 500, 0, 103), 15).empty());
}

// Open water with one buoy 2 m to port of the course; the boat drives straight past it.
ScenarioSpec passing_buoy() {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::buoy(6, 9.5)};
  s.episode.start = StartRule::kFixed;
  s.episode.start_x = 3, s.episode.start_y = 7.5, s.episode.start_heading = 0;
  s.observation.memory.sectors = 36;
  s.observation.memory.range = 15;
  s.observation.memory.age = 30;
  return s;
}

TEST(ObstacleMemory, TheEnvRemembersWhatItsFanNoLongerSees) {
  const ScenarioSpec s = passing_buoy();
  BatchEnv env(s, EnvConfig{});
  const EnvSpec& spec = env.spec();
  ASSERT_EQ(spec.obs_dim, 94 + 36);
  ASSERT_EQ(spec.memory_offset, 94);
  EXPECT_EQ(spec.observation.back().name, "memory");
  EXPECT_NE(spec.observation_layout.find("memory[36]"), std::string::npos);
  env.reset();
  const float forward[2] = {1.0f, 0.0f};
  for (int i = 0; i < 45; ++i) env.step(forward);
  ASSERT_LT(env.state().hull_x[0], 9.0f) << "still in the arena";
  ASSERT_GT(env.state().hull_x[0], 7.0f) << "past the buoy";
  const float* o = env.observations();
  EXPECT_EQ(*std::min_element(o + kObsLidar, o + 94), 1.0f) << "the fan sees nothing";
  const std::vector<float> memory(o + 94, o + 130);
  const auto nearest = std::min_element(memory.begin(), memory.end());
  ASSERT_LT(*nearest, 1.0f) << "the buoy is remembered";
  const int sector = static_cast<int>(nearest - memory.begin());
  EXPECT_GT(sector, 27) << "behind on the port quarter";  // bearings over 90 deg to port
  EXPECT_NEAR(*nearest * 15, std::hypot(env.state().hull_x[0] - 6, 9.5 - 7.5) - 0.3, 0.7);
}

TEST(ObstacleMemory, TheChannelIsBitwiseTheSameForAnyThreadCount) {
  ScenarioSpec s = test::scenario("phase2");
  s.observation.memory.sectors = 24;
  const auto run = [&](int threads) {
    EnvConfig c;
    c.num_worlds = 12, c.num_threads = threads, c.seed = 3;
    BatchEnv env(s, c);
    env.reset();
    std::vector<float> a(24);
    for (int i = 0; i < 150; ++i) {
      for (int w = 0; w < 12; ++w) a[2 * w] = 0.8f, a[2 * w + 1] = 0.4f * ((w + i / 30) % 3 - 1);
      env.step(a.data());
    }
    return env.state_hash();
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(ObstacleMemory, BadTablesNameTheKey) {
  const std::string base = "[observation.memory]\nsectors = 36\n";
  struct Case {
    std::string text, key;
  };
  for (const Case& c : {Case{"[observation.memory]\nsectors = 2\n", "observation.memory.sectors"},
                        Case{base + "range_m = 0\n", "observation.memory.range_m"},
                        Case{base + "cell_m = 0.01\n", "observation.memory.cell_m"},
                        Case{base + "range_m = 100\ncell_m = 0.1\n", "observation.memory.cell_m"},
                        Case{base + "depth = 3\n", "observation.memory.depth"}}) {
    try {
      load_scenario_file(resolve_scenario_path("phase1"), {c.text});
      ADD_FAILURE() << c.text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace usv::detail

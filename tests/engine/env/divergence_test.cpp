// Tests divergence containment (engine/src/env/episode.cpp, docs/environment.md#divergence):
// worlds driven into a runaway state by an absurd but valid vessel, or given NaN / infinite
// actions, end as Outcome::kDiverged and are reset, nothing non-finite reaches the outputs, and
// every other world is bitwise the same as in a run where the bad worlds behaved.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <vector>

namespace usv {
namespace {

constexpr int kAbsurdWorlds = 37;           // not a multiple of the lane width: a partial block too
const std::set<int> kRunaway = {3, 8, 33};  // full push on a 10 MN jet
const std::set<int> kNaN = {12, 20};        // NaN push or turn
const std::set<int> kInfinite = {21};       // infinite turn
bool bad(int w) { return kRunaway.count(w) || kNaN.count(w) || kInfinite.count(w); }

// Passes validation: a 15 kg hull with jets of 10^7 N each. At push ~1e-7 it is an ordinary
// boat (about the USV100's 5 N); at push 1 it leaves the arena within one action period.
ScenarioSpec absurd_scenario() {
  ScenarioSpec s = test::scenario("phase2");
  s.vessel.jets.max_thrust = 1e7;
  validate_vessel(s.vessel, "divergence_test");
  return s;
}

EnvConfig absurd_config(int threads) {
  EnvConfig c;
  c.num_worlds = kAbsurdWorlds;
  c.num_threads = threads;
  c.seed = 11;
  return c;
}

// Ordinary actions for every world, keyed by (world, step); the dirty run replaces the bad
// worlds' ones.
void actions(int t, bool dirty, std::vector<float>& a) {
  for (int w = 0; w < kAbsurdWorlds; ++w) {
    a[2 * w] = static_cast<float>(5e-7 * (0.6 + 0.4 * std::sin(0.05 * t + w)));
    a[2 * w + 1] = static_cast<float>(std::cos(0.03 * t * (w % 5)));
    if (!dirty) continue;
    if (kRunaway.count(w)) a[2 * w] = 1.0f;
    if (kNaN.count(w)) a[2 * w + (t % 2)] = std::numeric_limits<float>::quiet_NaN();
    if (kInfinite.count(w)) a[2 * w + 1] = -std::numeric_limits<float>::infinity();
  }
}

void expect_all_finite(const BatchEnv& env) {
  const int n = env.num_worlds() * env.obs_dim();
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(std::isfinite(env.observations()[i])) << i;
    ASSERT_TRUE(std::isfinite(env.final_observations()[i])) << i;
  }
  for (int w = 0; w < env.num_worlds(); ++w) ASSERT_TRUE(std::isfinite(env.rewards()[w])) << w;
}

TEST(Divergence, BadWorldsEndAsDivergedAndTheOthersAreBitwiseUnaffected) {
  const ScenarioSpec s = absurd_scenario();
  std::uint64_t dirty_hash[2] = {};
  for (const int threads : {1, 2}) {
    BatchEnv clean(s, absurd_config(threads)), dirty(s, absurd_config(threads));
    std::vector<float> a(2 * kAbsurdWorlds), b(2 * kAbsurdWorlds);
    int ordinary_ends = 0;
    for (int t = 0; t < 120; ++t) {
      actions(t, false, a);
      actions(t, true, b);
      clean.step(a.data());
      dirty.step(b.data());
      expect_all_finite(dirty);
      for (int w = 0; w < kAbsurdWorlds; ++w) {
        const EpisodeRecord& r = dirty.episode_records()[w];
        if (!bad(w)) {
          ordinary_ends += dirty.terminated()[w] || dirty.truncated()[w];
          if (dirty.terminated()[w]) {
            ASSERT_NE(r.outcome, Outcome::kDiverged) << w;
          }
          continue;
        }
        // every step of a bad world diverges: it starts at rest and runs away (or is refused)
        ASSERT_TRUE(dirty.terminated()[w]) << "world " << w << " step " << t;
        ASSERT_FALSE(dirty.truncated()[w]);
        ASSERT_EQ(r.outcome, Outcome::kDiverged) << w;
        ASSERT_EQ(r.length, 1);
        ASSERT_EQ(r.collision_obstacle, -1);
        ASSERT_EQ(dirty.rewards()[w], 0.0f);
        // reset to the finite start of a new episode
        const State& st = dirty.state();
        ASSERT_EQ(st.hull_u[w], 0.0f);
        ASSERT_EQ(dirty.episode_steps()[w], 0);
        ASSERT_TRUE(std::isfinite(st.hull_x[w]) && std::isfinite(st.hull_y[w]));
      }
    }
    EXPECT_GT(ordinary_ends, 0);  // the ordinary worlds' own episodes ended and reset too
    for (int w = 0; w < kAbsurdWorlds; ++w) {
      if (!bad(w)) {
        ASSERT_EQ(clean.world_hash(w), dirty.world_hash(w)) << "world " << w;
      }
    }
    // the divergence ran through the world's lane of the dynamics: the clean run's bad worlds
    // moved as boats do, the dirty run's never left their start
    EXPECT_NE(clean.world_hash(3), dirty.world_hash(3));
    for (const int w : kNaN) EXPECT_EQ(dirty.state().world_invalid_actions[w], 120u);
    EXPECT_EQ(dirty.state().world_invalid_actions[3], 0u);
    dirty_hash[threads - 1] = dirty.state_hash();
  }
  EXPECT_EQ(dirty_hash[0], dirty_hash[1]);  // containment is the same for any thread count
}

TEST(Divergence, FinalObservationIsThePreviousFiniteOne) {
  const ScenarioSpec s = absurd_scenario();
  BatchEnv env(s, absurd_config(1));
  std::vector<float> a(2 * kAbsurdWorlds);
  actions(0, false, a);
  for (int t = 0; t < 5; ++t) env.step(a.data());
  const int dim = env.obs_dim();
  const std::vector<float> before(env.observations() + 3 * dim, env.observations() + 4 * dim);
  a[2 * 3] = 1.0f;
  env.step(a.data());
  ASSERT_EQ(env.episode_records()[3].outcome, Outcome::kDiverged);
  EXPECT_EQ(env.episode_records()[3].length, 6);
  for (int i = 0; i < dim; ++i) EXPECT_EQ(env.final_observations()[3 * dim + i], before[i]) << i;
}

TEST(Divergence, OrdinaryScenariosNeverDiverge) {
  for (const char* name : {"phase1", "phase2", "test"}) {
    const ScenarioSpec s = test::scenario(name);
    EnvConfig c = absurd_config(2);
    BatchEnv env(s, c);
    std::vector<float> a(2 * kAbsurdWorlds);
    double fastest = 0, fastest_turn = 0;
    for (int t = 0; t < 150; ++t) {
      for (int w = 0; w < kAbsurdWorlds; ++w) {
        a[2 * w] = 1.0f;  // full push and hard turns: the fastest an ordinary boat goes
        a[2 * w + 1] = (w + t / 40) % 2 ? 1.0f : -1.0f;
      }
      env.step(a.data());
      for (int w = 0; w < kAbsurdWorlds; ++w) {
        if (env.terminated()[w]) {
          ASSERT_NE(env.episode_records()[w].outcome, Outcome::kDiverged);
        }
        fastest =
            std::max(fastest, std::hypot(double{env.state().hull_u[w]}, env.state().hull_v[w]));
        fastest_turn = std::max(fastest_turn, std::abs(double{env.state().hull_r[w]}));
      }
    }
    // far inside the limits (docs/environment.md#divergence)
    EXPECT_LT(fastest, 3 * env.model().top_speed) << name;
    EXPECT_LT(fastest_turn, 5.0) << name;
    std::printf("%s: top speed %.3f m/s, fastest %.3f m/s, fastest turn %.3f rad/s\n", name,
                env.model().top_speed, fastest, fastest_turn);
  }
}

}  // namespace
}  // namespace usv

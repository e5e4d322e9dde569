// Tests rl/src/eval/evaluate.cpp: outcome counts of a policy, their independence of threads and
// chunking, trivially bad policies, and the obs_dim check.
#include "usvrl/eval/evaluate.hpp"

#include "usvrl/ppo/ppo.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace usv::rl {
namespace {

ScenarioSpec phase1() { return load_scenario_file(resolve_scenario_path("phase1")); }

// A random actor whose actions vary with the observation, so episodes end in every way.
Policy random_policy(int obs_dim, std::uint64_t seed) {
  ActorCritic model(obs_dim, 2, modern_profile(), 0.3, seed);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::normal_distribution<float> normal(0.0f, 0.2f);
  for (Eigen::Index i = 0; i < model.actor.parameters().size(); ++i) {
    model.actor.parameters()[i] = normal(rng);
  }
  return policy_from_model(model, "phase1");
}

EvalSpec spec(int episodes, std::uint64_t seed, int threads, int chunk = 4096, int traced = 0) {
  EvalSpec s;
  s.episodes = episodes;
  s.seed = seed;
  s.threads = threads;
  s.chunk_worlds = chunk;
  s.traced_episodes = traced;
  return s;
}

void expect_same(const EvalResult& a, const EvalResult& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.collision, b.collision);
  EXPECT_EQ(a.lost, b.lost);
  EXPECT_EQ(a.mean_return, b.mean_return);  // bitwise: same episodes, summed in world order
  EXPECT_EQ(a.mean_steps, b.mean_steps);
}

TEST(EvaluatePolicy, CountsAddUpAndDoNotDependOnThreadsOrChunking) {
  const ScenarioSpec s = phase1();
  const Policy p = random_policy(94, 21);
  const EvalResult one = evaluate_policy(s, p, spec(32, 3, 1));
  EXPECT_EQ(one.episodes, 32);
  EXPECT_EQ(one.success + one.collision + one.lost, 32);
  EXPECT_EQ(one.policy_parameters, 180482);
  EXPECT_EQ(one.scenario, s.name);
  EXPECT_GT(one.mean_steps, 0);
  expect_same(one, evaluate_policy(s, p, spec(32, 3, 2)));
  expect_same(one, evaluate_policy(s, p, spec(32, 3, 2, 7)));   // chunks of 7 worlds
  expect_same(one, evaluate_policy(s, p, spec(32, 3, 1, 16)));  // and of 16
  // another seed is another sample of episodes
  const EvalResult other = evaluate_policy(s, p, spec(32, 4, 2));
  EXPECT_NE(one.mean_return, other.mean_return);
}

TEST(EvaluatePolicy, AStoppedBoatIsAlwaysLost) {
  // zero weights and an output bias of -20 on push: tanh = -1, push = 0, turn = 0
  Policy p = random_policy(94, 22);
  for (PolicyLayer& layer : p.layers) {
    layer.weight.setZero();
    layer.bias.setZero();
  }
  p.layers.back().bias[0] = -20.0f;
  const ScenarioSpec s = phase1();
  std::vector<EpisodeTrace> traces;
  const EvalResult r = evaluate_policy(s, p, spec(30, 1, 2, 4096, 3), "policy", &traces);
  ASSERT_EQ(traces.size(), 3u);
  for (int w = 0; w < 3; ++w) {
    EXPECT_EQ(traces[w].world, w);
    EXPECT_EQ(traces[w].outcome, Outcome::kLost);
    EXPECT_EQ(traces[w].x.size(), static_cast<std::size_t>(s.episode.max_steps));  // one per action
    EXPECT_EQ(traces[w].obstacle_x.size(), s.obstacles.size());
  }
  EXPECT_EQ(r.success, 0);
  EXPECT_EQ(r.collision, 0);
  EXPECT_EQ(r.lost, 30);
  EXPECT_EQ(r.mean_steps, s.episode.max_steps);  // every episode runs to the step limit
  EXPECT_DOUBLE_EQ(r.lost_ci.high, 1.0);
  EXPECT_NEAR(r.lost_ci.low, 0.8865, 1e-4);  // Wilson, 30 of 30
  EXPECT_DOUBLE_EQ(r.success_ci.low, 0.0);
  EXPECT_EQ(r.time_to_goal_s.n, 0);  // no successful episode: no time to the goal
}

TEST(EvaluatePolicy, ObsDimMismatchNamesThePolicy) {
  try {
    evaluate_policy(phase1(), random_policy(10, 23), spec(4, 1, 1), "p.usvpol");
    ADD_FAILURE() << "evaluated a policy of the wrong observation size";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("p.usvpol: obs_dim: 10"), std::string::npos) << message;
    EXPECT_NE(message.find("94"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace usv::rl

namespace usv::rl {
namespace {

// Full push, turning toward the goal: no lidar, so it reaches the goal unless something is in
// the way. A controller that is not a policy, through the same interface.
class HomingController final : public Controller {
 public:
  void act(const BatchEnv& env, const int* worlds, int count, float* actions) override {
    for (int i = 0; i < count; ++i) {
      const float bearing = env.observations()[worlds[i] * env.obs_dim() + 1];  // theta / pi
      actions[2 * i] = 1.0f;
      actions[2 * i + 1] = std::clamp(6.0f * bearing, -1.0f, 1.0f);
    }
  }
};

TEST(Evaluate, PathLengthFollowsTheTracedHull) {
  const ScenarioSpec s = phase1();
  HomingController homing;
  std::vector<EpisodeTrace> traces;
  const EvalResult r = evaluate(s, homing, spec(24, 5, 2, 4096, 24), &traces);
  EXPECT_EQ(r.policy_parameters, 0);
  // the trace holds the hull before every action; the path adds the last action's leg, which is
  // shorter than the top speed times one action period (0.1 s)
  std::vector<double> paths;
  for (const EpisodeTrace& t : traces) {
    if (t.outcome != Outcome::kSuccess) continue;
    double traced = 0;
    for (std::size_t i = 1; i < t.x.size(); ++i) {
      traced += std::hypot(t.x[i] - t.x[i - 1], t.y[i] - t.y[i - 1]);
    }
    paths.push_back(traced);
  }
  ASSERT_EQ(static_cast<int>(paths.size()), r.success);
  ASSERT_EQ(r.path_length_m.n, r.success);
  ASSERT_GE(r.success, 6) << "the homing controller should reach most goals";
  double traced_mean = 0;
  for (const double x : paths) traced_mean += x / paths.size();
  EXPECT_GE(r.path_length_m.mean, traced_mean);
  EXPECT_LE(r.path_length_m.mean, traced_mean + 0.25);
}

TEST(EvaluateCells, EachCellIsTheScenarioWrittenWithItsSettings) {
  ScenarioSpec s = phase1();
  const Policy p = random_policy(94, 25);
  PolicyController controller(p, 2);
  const std::vector<EvalCell> cells = {{-1, -1}, {3, 0.0}, {-1, 0.5}, {1, 1.0}};
  const std::vector<EvalResult> grid =
      evaluate_cells(s, controller, cells, spec(8, 9, 2, 5));  // two chunks
  ASSERT_EQ(grid.size(), cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    ScenarioSpec written = s;
    if (cells[c].wave_level >= 0) {
      written.water.waves = wave_level(cells[c].wave_level);
      written.water.waves.direction = s.water.waves.direction;
    }
    if (cells[c].noise_variance >= 0) written.lidar.noise_variance = cells[c].noise_variance;
    SCOPED_TRACE("cell " + std::to_string(c));
    expect_same(grid[c], evaluate_policy(written, p, spec(8, 9, 1)));
    EXPECT_EQ(grid[c].episodes, 8);
    EXPECT_EQ(grid[c].cell.wave_level, cells[c].wave_level);
  }
  // resolved settings: the scenario's noise where the cell kept it
  EXPECT_EQ(grid[0].cell.noise_variance, s.lidar.noise_variance);
  EXPECT_EQ(grid[2].cell.noise_variance, 0.5);
  // the settings matter for this policy: not every cell is the same
  bool differ = false;
  for (const EvalResult& r : grid) differ |= r.mean_return != grid[0].mean_return;
  EXPECT_TRUE(differ);
}

TEST(EvaluateCells, BadCellsAndSpecsAreRefused) {
  const ScenarioSpec s = phase1();
  const Policy p = random_policy(94, 26);
  PolicyController controller(p, 1);
  EXPECT_THROW(evaluate_cells(s, controller, {}, spec(4, 1, 1)), InputError);
  EXPECT_THROW(evaluate_cells(s, controller, {{5, 0.0}}, spec(4, 1, 1)), InputError);
  EXPECT_THROW(evaluate_cells(s, controller, {{1, std::nan("")}}, spec(4, 1, 1)), InputError);
  EXPECT_THROW(evaluate_cells(s, controller, {{1, 0.0}}, spec(0, 1, 1)), InputError);
}

}  // namespace
}  // namespace usv::rl

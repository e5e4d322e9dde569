// Tests engine/src/env/env_sensors.cpp, sensors/lidar_faults.hpp and the [sensors] table
// (docs/environment.md#sensors): each sensor's error lands on its own entries of the observation
// with the spread it is given, never on the truth the reward reads, and the same for any thread
// count.
#include "support/scenes.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace usv {
namespace {

constexpr int kSensorWorlds = 16;
constexpr int kSensorSteps = 30;

// Observations, true pooled ranges and rewards of every step under a fixed action.
struct Record {
  std::vector<std::vector<float>> obs, truth, reward;
  std::uint64_t hash = 0;
};

Record record(const ScenarioSpec& scenario, int threads = 1) {
  EnvConfig config;
  config.num_worlds = kSensorWorlds;
  config.num_threads = threads;
  config.seed = 9;
  BatchEnv env(scenario, config);
  const std::size_t features = env.obs_dim() - kObsLidar;
  Record r;
  std::vector<float> actions(2 * kSensorWorlds);
  for (int w = 0; w < kSensorWorlds; ++w) actions[2 * w] = 0.7f, actions[2 * w + 1] = 0.2f;
  for (int t = 0; t < kSensorSteps; ++t) {
    env.step(actions.data());
    r.obs.emplace_back(env.observations(), env.observations() + kSensorWorlds * env.obs_dim());
    r.truth.emplace_back(env.true_features(), env.true_features() + kSensorWorlds * features);
    r.reward.emplace_back(env.rewards(), env.rewards() + kSensorWorlds);
  }
  r.hash = env.state_hash();
  return r;
}

// Entry `i` of every world and step, `got` minus `want`.
std::vector<double> differences(const Record& got, const Record& want, int obs_dim, int i) {
  std::vector<double> d;
  for (int t = 0; t < kSensorSteps; ++t) {
    for (int w = 0; w < kSensorWorlds; ++w)
      d.push_back(got.obs[t][w * obs_dim + i] - want.obs[t][w * obs_dim + i]);
  }
  return d;
}

double rms(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v) sum += x * x;
  return std::sqrt(sum / v.size());
}

TEST(Sensors, PoseNoiseIsOnTheNavigationEntriesOnly) {
  const ScenarioSpec plain = test::scenario("phase2");
  const EnvSpec spec = describe(plain);
  const Record truth = record(plain);
  const Record noisy = record(
      test::scenario("phase2", {"sensors.speed_sigma_mps = 0.1", "sensors.yaw_rate_sigma_dps = 5.0",
                                "sensors.gnss_sigma_m = 0.3"}));
  EXPECT_EQ(noisy.reward, truth.reward);  // the boat moved as it did, rewarded on the truth
  EXPECT_EQ(noisy.truth, truth.truth);
  for (int t = 0; t < kSensorSteps; ++t) {
    for (int w = 0; w < kSensorWorlds; ++w) {
      for (int i = kObsLidar; i < spec.obs_dim; ++i) {
        ASSERT_EQ(noisy.obs[t][w * spec.obs_dim + i], truth.obs[t][w * spec.obs_dim + i]);
      }
    }
  }
  // each reading scattered as it is given (the surge scale is 1 / top speed, yaw 1 / (1 rad/s))
  const double surge = rms(differences(noisy, truth, spec.obs_dim, kObsSurge)) / spec.scale.surge;
  EXPECT_NEAR(surge, 0.1, 0.02);
  const double yaw =
      rms(differences(noisy, truth, spec.obs_dim, kObsYawRate)) / spec.scale.yaw_rate;
  EXPECT_NEAR(yaw, 5.0 * kPi / 180, 0.02);
  const double distance =
      rms(differences(noisy, truth, spec.obs_dim, kObsGoalDistance)) / spec.scale.goal_distance;
  EXPECT_NEAR(distance, 0.3, 0.06);
}

TEST(Sensors, TheGnssBiasDriftsSlowlyAroundItsSpread) {
  const ScenarioSpec plain = test::scenario("phase2");
  const EnvSpec spec = describe(plain);
  const Record truth = record(plain);
  const Record biased = record(test::scenario(
      "phase2", {"sensors.gnss_bias_sigma_m = 1.0", "sensors.gnss_bias_time_s = 60"}));
  const std::vector<double> e = differences(biased, truth, spec.obs_dim, kObsGoalDistance);
  // a bias of 1 m per coordinate moves the goal distance by about 1 m, nearly the same from one
  // step to the next: its innovation per 0.1 s step is sqrt(1 - exp(-0.2 / 60)) = 5.8 % of its
  // spread (white noise of the same spread would change by 113 % on average)
  EXPECT_NEAR(rms(e) / spec.scale.goal_distance, 1.0, 0.4);
  double step_change = 0;
  for (std::size_t k = kSensorWorlds; k < e.size(); ++k)
    step_change += std::fabs(e[k] - e[k - kSensorWorlds]);
  step_change /= e.size() - kSensorWorlds;
  EXPECT_LT(step_change, 0.15 * rms(e));
}

TEST(Sensors, ALostReturnSeesNothingAndReturnsAreQuantised) {
  const ScenarioSpec plain = test::scenario("test");
  const EnvSpec spec = describe(plain);
  const Record truth = record(plain);
  int near = 0;
  for (const auto& step : truth.obs) {
    for (int w = 0; w < kSensorWorlds; ++w) {
      for (int i = kObsLidar; i < spec.obs_dim; ++i) near += step[w * spec.obs_dim + i] < 1.0f;
    }
  }
  ASSERT_GT(near, 0);
  const Record lost = record(test::scenario("test", {"sensors.lidar_dropout = 1.0"}));
  const Record coarse = record(test::scenario("test", {"sensors.lidar_resolution_m = 0.5"}));
  const double max_range = plain.lidar.max_range;
  for (int t = 0; t < kSensorSteps; ++t) {
    for (int w = 0; w < kSensorWorlds; ++w) {
      for (int i = kObsLidar; i < spec.obs_dim; ++i) {
        ASSERT_EQ(lost.obs[t][w * spec.obs_dim + i], 1.0f);
        const double range = coarse.obs[t][w * spec.obs_dim + i] * max_range;
        ASSERT_NEAR(range / 0.5, std::round(range / 0.5), 1e-3) << range;
      }
    }
  }
}

// Sectors of the downward rings that see nearer than the truth: the water's returns.
int water_returns(const std::string& level) {
  const std::vector<std::string> sea = {"water.level = \"" + level + "\"",
                                        "sensors.lidar_surface_returns_per_m = 0.05"};
  const ScenarioSpec s = test::scenario("phase2", sea);
  const EnvSpec spec = describe(s);
  const Record r = record(s);
  int count = 0;
  for (int t = 0; t < kSensorSteps; ++t) {
    for (int w = 0; w < kSensorWorlds; ++w) {
      for (int f = 0; f < spec.obs_dim - kObsLidar; ++f) {
        const float seen = r.obs[t][w * spec.obs_dim + kObsLidar + f] / spec.scale.range;
        count += seen < r.truth[t][w * (spec.obs_dim - kObsLidar) + f] - 1e-3f;
      }
    }
  }
  return count;
}

TEST(Sensors, WaterReturnsGrowWithTheWaves) {
  const int calm = water_returns("calm"), low = water_returns("I"), high = water_returns("III");
  EXPECT_EQ(calm, 0);
  EXPECT_GT(low, 0);
  EXPECT_GT(high, 2 * low);
}

TEST(Sensors, TheSameForAnyThreadCount) {
  const ScenarioSpec s = test::scenario(
      "test", {"sensors.gnss_sigma_m = 0.5", "sensors.gnss_bias_sigma_m = 1",
               "sensors.heading_sigma_deg = 2", "sensors.lidar_dropout = 0.1",
               "sensors.lidar_resolution_m = 0.03", "sensors.lidar_surface_returns_per_m = 0.02",
               "timing.pose_delay_s = 0.128"});
  const Record one = record(s, 1), two = record(s, 2);
  EXPECT_EQ(one.hash, two.hash);
  EXPECT_EQ(one.obs, two.obs);
}

TEST(SensorsFile, BadSensorsAreRefusedByKey) {
  const auto message = [](const std::string& line) {
    try {
      test::scenario("phase2", {line});
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("sensors.lidar_dropout = 1.5").find("sensors.lidar_dropout"),
            std::string::npos);
  EXPECT_NE(message("sensors.gnss_sigma_m = -1").find("sensors.gnss_sigma_m"), std::string::npos);
  EXPECT_NE(message("sensors.gnss_bias_time_s = 0").find("sensors.gnss_bias_time_s"),
            std::string::npos);
  EXPECT_NE(message("sensors.compass = 1").find("sensors.compass: unknown key"), std::string::npos);
}

}  // namespace
}  // namespace usv

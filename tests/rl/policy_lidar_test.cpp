// Tests rl::adopt_policy_lidar and rl::lidar_overrides (rl/src/policy/observation_contract.cpp):
// a policy acts in a scenario with the lidar it was trained with.
#include "policy_fixtures.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace usv::rl {
namespace {

using namespace test_policy;

// A policy trained with another lidar brings it into the scenario it acts in, noise aside, and
// says so once; its overrides rebuild the same lidar from a file.
TEST(PolicyFile, APolicyBringsItsOwnLidar) {
  const std::vector<std::string> wide = {"lidar.rings_deg = [1, -1, -3, -7, -15]",
                                         "lidar.fan_deg = 360", "lidar.sectors = 60",
                                         "lidar.max_range_m = 25"};
  const ScenarioSpec trained = load_scenario_file(resolve_scenario_path("phase2"), wide);
  Policy p = policy_from_model(trained_like_model(describe(trained).obs_dim, true, 5), "phase2");
  p.contract = observation_contract(trained);
  ScenarioSpec scenario = load_scenario_file(resolve_scenario_path("phase2"));
  scenario.lidar.noise_variance = 0.2;
  ASSERT_NE(describe(scenario).obs_dim, p.obs_dim());
  EXPECT_TRUE(adopt_policy_lidar(p, scenario));
  EXPECT_EQ(describe(scenario).obs_dim, 4 + 5 * 60);
  EXPECT_EQ(scenario.lidar.ring_elevations, trained.lidar.ring_elevations);
  EXPECT_EQ(scenario.lidar.max_range, 25);
  EXPECT_EQ(scenario.lidar.noise_variance, 0.2);
  EXPECT_FALSE(adopt_policy_lidar(p, scenario));
  ScenarioSpec rebuilt = load_scenario_file(resolve_scenario_path("phase1"), lidar_overrides(p));
  EXPECT_FALSE(adopt_policy_lidar(p, rebuilt));
  EXPECT_EQ(describe(rebuilt).obs_dim, p.obs_dim());
  // the paper's lidar in a paper scenario: nothing to bring
  Policy paper = p;
  paper.contract = observation_contract(load_scenario_file(resolve_scenario_path("phase2")));
  ScenarioSpec plain = load_scenario_file(resolve_scenario_path("phase1"));
  EXPECT_FALSE(adopt_policy_lidar(paper, plain));
}

}  // namespace
}  // namespace usv::rl

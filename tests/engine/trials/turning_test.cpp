// Tests engine/src/trials/turning.cpp: Table 2 within the paper's own 8 % bound.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(Turning, EveryMetricWithinEightPercentOfTheRealBoat) {
  const Model m = test::usv100_model();
  const VesselSpec v = test::usv100();
  const TrialData paper = paper_trial_data();
  ASSERT_EQ(v.trial_approach_speeds.size(), paper.turning.size());
  double sum = 0;
  int count = 0;
  for (std::size_t t = 0; t < paper.turning.size(); ++t) {
    const TurningReference& ref = paper.turning[t];
    const TurningResult r = run_turning(m, v.trial_approach_speeds[t], ref.yaw_rate);
    EXPECT_NEAR(r.yaw_rate, ref.yaw_rate, 0.01 * ref.yaw_rate) << "scenario " << ref.scenario;
    for (int k = 0; k < 4; ++k) {
      const double error = std::fabs(r.metric[k] - ref.actual[k]) / ref.actual[k];
      EXPECT_LT(error, 0.08) << "scenario " << ref.scenario << " " << kTurningMetrics[k] << ": "
                             << r.metric[k] << " vs " << ref.actual[k];
      sum += error;
      ++count;
    }
  }
  // below the paper's own simulator, 4.77 % mean (Table 2)
  EXPECT_LT(sum / count, 0.0477);
}

TEST(Turning, OppositeCommandsGiveMirrorCircles) {
  const Model m = test::usv100_model();
  const TurningResult port = run_turning_with_commands(m, 0.7, 0.5);
  const TurningResult starboard = run_turning_with_commands(m, 0.7, -0.5);
  EXPECT_GT(port.yaw_rate, 0);
  EXPECT_LT(starboard.yaw_rate, 0);
  EXPECT_NEAR(port.yaw_rate, -starboard.yaw_rate, 1e-5);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(port.metric[k], starboard.metric[k], 1e-4) << kTurningMetrics[k];
  }
  ASSERT_EQ(port.y.size(), starboard.y.size());
  for (std::size_t i = 0; i < port.y.size(); i += 25) EXPECT_NEAR(port.y[i], -starboard.y[i], 1e-4);
}

TEST(Turning, GeometryIsConsistent) {
  const Model m = test::usv100_model();
  const TurningResult r = run_turning_with_commands(m, 0.8, 0.6);
  // steady diameter agrees with 2 U / r, and the circle opens wider than it finally settles
  EXPECT_NEAR(r.metric[3], 2 * r.speed / r.yaw_rate, 0.02 * r.metric[3]);
  EXPECT_GT(r.metric[0], 0.5 * r.metric[3]);  // advance beyond the steady radius
  EXPECT_GT(r.metric[1], r.metric[2]);        // tactical diameter beyond the transfer
}

TEST(Turning, SolvedTurnReachesTheTargetYawRate) {
  const Model m = test::usv100_model();
  const TurningResult r = run_turning(m, 1.0, -0.4);
  EXPECT_LT(r.turn, 0);
  EXPECT_NEAR(r.yaw_rate, -0.4, 0.004);
  EXPECT_NEAR(steady_yaw_rate(m, r.push, r.turn), -0.4, 0.004);
}

}  // namespace
}  // namespace usv

// Tests engine/src/trials/braking.cpp: Table 1 within the paper's own 6 % bound.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(Braking, EveryGlideDistanceWithinSixPercentOfTheRealBoat) {
  const Model m = test::usv100_model();
  const TrialData paper = paper_trial_data();
  double sum = 0;
  for (const BrakingReference& b : paper.braking) {
    const BrakingResult r = run_braking(m, b.speed);
    const double error = std::fabs(r.glide - b.actual) / b.actual;
    EXPECT_LT(error, 0.06) << b.speed << " m/s: " << r.glide << " m vs " << b.actual << " m";
    sum += error;
  }
  // below the paper's own simulator, 5.56 % mean (Table 1)
  EXPECT_LT(sum / paper.braking.size(), 0.0556);
}

TEST(Braking, GlideGrowsWithSpeedAndEndsBelowTheStopSpeed) {
  const Model m = test::usv100_model();
  double previous = 0;
  for (const double speed : {0.3, 0.6, 0.9, 1.2}) {
    const BrakingResult r = run_braking(m, speed);
    EXPECT_GT(r.glide, previous);
    EXPECT_GT(r.time, 1.0);
    EXPECT_LT(r.time, TrialProtocol{}.max_time);
    EXPECT_NEAR(r.y.back(), 0.0, 1e-6);
    previous = r.glide;
  }
}

TEST(Braking, PushForSpeedHoldsTheSpeed) {
  const Model m = test::usv100_model();
  const double push = push_for_speed(m, 0.9);
  EXPECT_GT(push, 0.0);
  EXPECT_LT(push, 1.0);
  EXPECT_NEAR(push_for_speed(m, m.top_speed), 1.0, 1e-6);
}

}  // namespace
}  // namespace usv

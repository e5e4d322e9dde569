// rl/src/nav/switching.cpp: the nearest return ignores the water, and the helm goes to the
// policy inside the switching range and back to pursuit after the hold.
#include "usvrl/nav/switching.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl::nav {
namespace {

TEST(NavSwitching, NearestReturnSkipsSectorsAtTheirRingsReach) {
  // ring 0 rises (reach = max range 10 m), ring 1 meets the water at 2.8 m
  const float reach[2] = {10.0f, 2.8f};
  float features[2 * 3] = {10, 10, 10, 2.8f, 2.8f, 2.8f};
  EXPECT_TRUE(std::isinf(nearest_return(features, 2, 3, reach)));
  features[1] = 7.5f;  // a buoy ahead
  EXPECT_FLOAT_EQ(nearest_return(features, 2, 3, reach), 7.5f);
  features[5] = 1.2f;  // a reef the downward ring sees
  EXPECT_FLOAT_EQ(nearest_return(features, 2, 3, reach), 1.2f);
}

TEST(NavSwitching, PolicyDrivesInsideTheRangeAndHoldsAfter) {
  SwitchingRule rule(6.0, 2);
  EXPECT_FALSE(rule.policy_drives(INFINITY));  // open water from the start: pursuit
  EXPECT_FALSE(rule.policy_drives(8.0));
  EXPECT_TRUE(rule.policy_drives(5.9));  // an obstacle inside the range
  EXPECT_TRUE(rule.policy_drives(3.0));
  EXPECT_TRUE(rule.policy_drives(INFINITY));  // held for 2 actions after the last return
  EXPECT_TRUE(rule.policy_drives(INFINITY));
  EXPECT_FALSE(rule.policy_drives(INFINITY));  // then pursuit again
  EXPECT_TRUE(rule.policy_drives(1.0));
}

}  // namespace
}  // namespace usv::rl::nav

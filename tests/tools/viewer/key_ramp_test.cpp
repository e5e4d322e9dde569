// Tests tools/viewer/src/key_ramp.cpp and keys.cpp: held keys ramp, released keys return, taps
// between two actions are not lost.
#include "usvviewer/key_ramp.hpp"

#include "usvviewer/keys.hpp"

#include <gtest/gtest.h>

namespace usv::viewer {
namespace {

constexpr double kDt = 0.1;

// One action, as the session takes it: the ramp reads the keys, then their presses are over.
void act(KeyRamp& ramp, HeldKeys& keys) {
  ramp.advance(keys, kDt);
  keys.end_action();
}

TEST(KeyRamp, HeldUpRampsPushToFullThenReleasedReturns) {
  KeyRamp ramp;
  HeldKeys keys;
  keys.apply(Key::kUp, true);
  const float expected[] = {0.2f, 0.4f, 0.6f, 0.8f, 1.0f, 1.0f, 1.0f};
  for (const float push : expected) {
    act(ramp, keys);
    EXPECT_NEAR(ramp.push(), push, 1e-6);
    EXPECT_EQ(ramp.turn(), 0.0f);
  }
  EXPECT_EQ(ramp.push(), 1.0f);  // exact at the end
  keys.apply(Key::kUp, false);
  act(ramp, keys);
  EXPECT_NEAR(ramp.push(), 0.9f, 1e-6);  // returns at 1 per second
  keys.apply(Key::kDown, true);
  act(ramp, keys);
  EXPECT_NEAR(ramp.push(), 0.5f, 1e-6);  // brakes at 4 per second
  act(ramp, keys);
  act(ramp, keys);
  EXPECT_EQ(ramp.push(), 0.0f);  // never below zero
}

TEST(KeyRamp, LeftIsPortRightIsStarboardBothRecentre) {
  KeyRamp ramp;
  HeldKeys keys;
  keys.apply(Key::kLeft, true);
  act(ramp, keys);
  EXPECT_NEAR(ramp.turn(), 0.25f, 1e-6);
  for (int k = 0; k < 5; ++k) act(ramp, keys);
  EXPECT_EQ(ramp.turn(), 1.0f);
  keys.apply(Key::kRight, true);  // both held: back to the centre at 5 per second
  act(ramp, keys);
  EXPECT_NEAR(ramp.turn(), 0.5f, 1e-6);
  act(ramp, keys);
  EXPECT_EQ(ramp.turn(), 0.0f);
  keys.apply(Key::kLeft, false);  // right alone: starboard
  act(ramp, keys);
  EXPECT_NEAR(ramp.turn(), -0.25f, 1e-6);
  keys.apply(Key::kRight, false);
  act(ramp, keys);
  EXPECT_EQ(ramp.turn(), 0.0f);
  ramp.reset();
  EXPECT_EQ(ramp.push(), 0.0f);
}

TEST(HeldKeys, ATapBetweenTwoActionsCountsForTheNext) {
  HeldKeys keys;
  keys.apply(Key::kLeft, true);
  keys.apply(Key::kLeft, false);
  EXPECT_FALSE(keys.held(Key::kLeft));
  EXPECT_TRUE(keys.active(Key::kLeft));
  KeyRamp ramp;
  act(ramp, keys);
  EXPECT_NEAR(ramp.turn(), 0.25f, 1e-6);
  EXPECT_FALSE(keys.active(Key::kLeft));
  // a repeat of a held key is not a new press
  keys.apply(Key::kUp, true);
  keys.end_action();
  keys.apply(Key::kUp, true);
  EXPECT_TRUE(keys.active(Key::kUp));
  keys.release_all();
  EXPECT_FALSE(keys.active(Key::kUp));
}

TEST(Keys, NamesRoundTrip) {
  for (int k = 0; k < kNumKeys; ++k) {
    const Key key = static_cast<Key>(k);
    ASSERT_TRUE(parse_key(key_name(key)).has_value());
    EXPECT_EQ(*parse_key(key_name(key)), key);
  }
  EXPECT_FALSE(parse_key("UP").has_value());
  EXPECT_FALSE(parse_key("w").has_value());
}

}  // namespace
}  // namespace usv::viewer

// The key-ramp controller (usvviewer/key_ramp.hpp).
#include "usvviewer/key_ramp.hpp"

#include <algorithm>

namespace usv::viewer {
namespace {

// `value` moved toward `target` by at most `step`, landing on it exactly.
double approach(double value, double target, double step) {
  return value < target ? std::min(target, value + step) : std::max(target, value - step);
}

}  // namespace

void KeyRamp::advance(const HeldKeys& keys, double dt) {
  // push: up and down cancel each other, like left and right below
  const bool up = keys.active(Key::kUp), down = keys.active(Key::kDown);
  double push = push_;
  if (up && !down) {
    push = approach(push, 1.0, spec_.push_rise * dt);
  } else if (down && !up) {
    push = approach(push, 0.0, spec_.push_brake * dt);
  } else {
    push = approach(push, 0.0, spec_.push_return * dt);
  }
  // turn: a held key ramps toward its end; reversing first recentres at the return rate
  const bool left = keys.active(Key::kLeft), right = keys.active(Key::kRight);
  double turn = turn_;
  const double target = left == right ? 0.0 : (left ? 1.0 : -1.0);
  const bool returning = target == 0.0 || (target > 0 ? turn < 0 : turn > 0);
  turn = approach(turn, target, (returning ? spec_.turn_return : spec_.turn_rise) * dt);
  push_ = static_cast<float>(push);
  turn_ = static_cast<float>(turn);
}

}  // namespace usv::viewer

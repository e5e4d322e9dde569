#pragma once
/// @file key_ramp.hpp
/// The key-ramp controller of the teleop: the person's keys become the env action (push, turn).
/// Held keys ramp the command at a fixed rate, released keys let it return to neutral, so a
/// keyboard's on/off buttons give the smooth commands a joystick would (docs/teleop.md#keys).

#include "usvviewer/keys.hpp"

namespace usv::viewer {

/// Ramp rates in command units per second of simulated time (push in [0, 1], turn in [-1, 1]).
struct RampSpec {
  double push_rise = 2.0;    // up held: full push after 0.5 s
  double push_brake = 4.0;   // down held: from full to zero in 0.25 s
  double push_return = 1.0;  // neither: back to zero in 1 s
  double turn_rise = 2.5;    // left or right held: full helm after 0.4 s
  double turn_return = 5.0;  // neither (or both): back to centre in 0.2 s
};

/// The command, advanced once per action period by the keys active during it.
class KeyRamp {
 public:
  explicit KeyRamp(const RampSpec& spec = {}) : spec_(spec) {}

  /// Moves push and turn by the keys `keys` for one action of `dt` [s] and returns them. Up
  /// raises push, down lowers it, neither (or both) lets it decay to 0; left turns to port
  /// (turn > 0, the engine's convention), right to starboard, neither or both recentre. The
  /// result is clamped to push in [0, 1], turn in [-1, 1], and exact at the ends.
  void advance(const HeldKeys& keys, double dt);

  float push() const { return push_; }
  float turn() const { return turn_; }
  /// Back to neutral (a new episode starts with the helm centred and no push).
  void reset() { push_ = turn_ = 0; }

 private:
  RampSpec spec_;
  float push_ = 0, turn_ = 0;
};

}  // namespace usv::viewer

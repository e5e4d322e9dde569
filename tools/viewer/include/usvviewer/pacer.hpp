#pragma once
/// @file pacer.hpp
/// Real-time pacing: simulated time advances `speed` times as fast as the wall clock, one action
/// period at a time, as the paper's operator saw it (0.1 s per action at speed 1).

#include <chrono>

namespace usv::viewer {

class Pacer {
 public:
  /// Pacing off (`real_time` false): wait_until returns at once (scripted runs, tests).
  explicit Pacer(bool real_time, double speed = 1) : real_time_(real_time), speed_(speed) {}

  /// Sleeps until the wall-clock moment of simulated time `sim_time` [s]. A session that fell
  /// more than a quarter second behind (a slow frame, a pause) starts afresh from now instead of
  /// rushing to catch up.
  void wait_until(double sim_time);
  /// Simulated seconds per wall-clock second; takes effect from the current simulated time.
  void set_speed(double speed, double sim_time);
  double speed() const { return speed_; }
  /// Forgets the anchor (after a pause): the next wait_until starts from now.
  void restart() { anchored_ = false; }

 private:
  using Clock = std::chrono::steady_clock;
  bool real_time_;
  double speed_;
  bool anchored_ = false;
  Clock::time_point anchor_wall_;
  double anchor_sim_ = 0;
};

}  // namespace usv::viewer

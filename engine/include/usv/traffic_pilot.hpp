#pragma once
/// @file traffic_pilot.hpp
/// What steers a `motion = "policy"` traffic vessel (docs/traffic.md#policy-vessels): the engine
/// simulates such a vessel as a second boat of the scenario's vessel model and observes for it
/// as it observes for the boat; a pilot, attached per [[traffic.vessels]] entry, turns those
/// observations into actions. The learner's pilot is a frozen policy file
/// (usvrl/policy/traffic_pilots.hpp); the engine itself reads no policy.

namespace usv {

class TrafficPilot {
 public:
  virtual ~TrafficPilot() = default;
  /// Actions (push, turn) per row into `actions` [rows x 2] from `observations` [rows x stride],
  /// each row laid out as BatchEnv::observations() (the env's EnvSpec). Each action must depend
  /// on its own row only, so that the env stays bitwise the same for any thread count.
  virtual void act(const float* observations, int rows, int stride, float* actions) = 0;
};

}  // namespace usv

#pragma once
// Action -> water-jet commands (docs/physics.md#actuators-twin-stern-water-jets).

#include "usv/fast_math.hpp"
#include "usv/model.hpp"

#include <cmath>

namespace usv {

/// 1 - exp(-dt / tau): the exact discretisation of a first-order lag over one physics step
/// (1: no lag).
inline Real lag_blend(double dt, double tau) {
  return tau > 0.0 ? static_cast<Real>(1.0 - std::exp(-dt / tau)) : Real(1);
}

template <class T>
struct JetCommand {
  T thrust_port;       // [N]
  T thrust_starboard;  // [N]
  T nozzle_angle;      // [rad] thrust direction from body +x, CCW positive
};

/// push in [0, 1], turn in [-1, 1]; turn > 0 yaws to port (CCW). Both nozzles deflect by
/// -turn * max_angle, and the thrust splits T = push (1 -/+ gain * turn) between port and
/// starboard, each clipped to [0, max_thrust]: nozzle steering and differential thrust add.
template <class T>
inline JetCommand<T> jet_command(const Model& m, T push, T turn) {
  const T split = m.jet_differential_gain * turn;
  return JetCommand<T>{
      math::clamp<T>(m.jet_max_thrust * push * (Real(1) - split), 0, m.jet_max_thrust),
      math::clamp<T>(m.jet_max_thrust * push * (Real(1) + split), 0, m.jet_max_thrust),
      -turn * m.jet_max_nozzle_angle};
}

}  // namespace usv

// Emergency braking trial (Sec. 2.3.1, Table 1) and straight-line speed relations.
#include "trials/trial_runner.hpp"

#include "usv/trials.hpp"

#include <cmath>

namespace usv {

double push_for_speed(const Model& model, double u) {
  // Straight, calm, still air, settled: the two jets' thrust 2 T_max push balances the surge
  // resistance and the air drag of the topsides moving at u.
  const double air_drag = model.wind_coef_x * u * std::fabs(u);
  return (surge_resistance(model, static_cast<Real>(u)) + air_drag) / (2.0 * model.jet_max_thrust);
}

BrakingResult run_braking(const Model& model, double speed, const TrialProtocol& protocol) {
  BrakingResult result;
  result.speed = speed;
  detail::TrialWorld world(model, speed, push_for_speed(model, speed), 0.0);
  world.command(0.0, 0.0);
  const double stop_speed =
      model.vessel.trial_stop_speed > 0.0 ? model.vessel.trial_stop_speed : protocol.stop_speed;
  const int steps = static_cast<int>(protocol.max_time / world.dt());
  const int sample_every = std::max(1, static_cast<int>(std::lround(0.1 / world.dt())));
  for (int i = 0; i < steps; ++i) {
    if (i % sample_every == 0) {
      result.x.push_back(world.x());
      result.y.push_back(world.y());
    }
    const double x0 = world.x(), u0 = world.u();
    world.substep();
    const double x1 = world.x(), u1 = world.u();
    if (u1 < stop_speed) {
      // linear interpolation to the instant u crosses the stop speed
      const double f = (u0 - stop_speed) / (u0 - u1);
      result.glide = x0 + f * (x1 - x0);
      result.time = (i + f) * world.dt();
      return result;
    }
  }
  result.glide = world.x();
  result.time = protocol.max_time;
  return result;
}

}  // namespace usv

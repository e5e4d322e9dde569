// Turning-circle ("spin") trial (Sec. 2.3.2, Table 2). Advance and transfer are read at 90
// degrees of heading change and the tactical diameter at 180 (MSS turncircle.m); the steady
// diameter is the extent of the track over the third full revolution.
#include "trials/trial_runner.hpp"

#include "usv/fast_math.hpp"
#include "usv/trials.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv {
namespace {

constexpr double kHalfPi = 0.5 * kPi;

// Heading change since the last call, unwrapped.
struct HeadingTracker {
  double previous = 0, total = 0;
  double update(double psi) {
    total += math::wrap_angle<Real>(static_cast<Real>(psi - previous));
    previous = psi;
    return total;
  }
};

}  // namespace

double speed_for_push(const Model& model, double push) {
  double lo = 0.0, hi = 50.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (push_for_speed(model, mid) < push ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double steady_yaw_rate(const Model& model, double push, double turn) {
  constexpr double kSettle = 24.0, kAverage = 6.0;  // [s] several surge time constants
  detail::TrialWorld world(model, speed_for_push(model, push), push, 0.0);
  world.command(push, turn);
  HeadingTracker heading;
  const int settle = static_cast<int>(kSettle / world.dt());
  const int average = static_cast<int>(kAverage / world.dt());
  for (int i = 0; i < settle; ++i) {
    world.substep();
    heading.update(world.psi());
  }
  const double start = heading.total;
  for (int i = 0; i < average; ++i) {
    world.substep();
    heading.update(world.psi());
  }
  return (heading.total - start) / (average * world.dt());
}

TurningResult run_turning_with_commands(const Model& model, double push, double turn,
                                        const TrialProtocol& protocol) {
  TurningResult result;
  result.push = push;
  result.turn = turn;
  result.approach_speed = speed_for_push(model, push);
  std::fill(std::begin(result.metric), std::end(result.metric),
            std::numeric_limits<double>::quiet_NaN());
  detail::TrialWorld world(model, result.approach_speed, push, 0.0);
  world.command(push, turn);
  const double side = turn >= 0.0 ? 1.0 : -1.0;
  HeadingTracker heading;
  double x_min = 1e30, x_max = -1e30, y_min = 1e30, y_max = -1e30;
  double speed_sum = 0;
  int speed_samples = 0;
  double steady_start_time = -1;
  const int steps = static_cast<int>(protocol.max_time / world.dt());
  const int sample_every = std::max(1, static_cast<int>(std::lround(0.1 / world.dt())));
  for (int i = 0; i < steps; ++i) {
    if (i % sample_every == 0) {
      result.x.push_back(world.x());
      result.y.push_back(world.y());
    }
    const double x0 = world.x(), y0 = side * world.y(), turned0 = side * heading.total;
    world.substep();
    const double turned1 = side * heading.update(world.psi());
    const double x1 = world.x(), y1 = side * world.y();
    const auto crossing = [&](double angle) {
      return turned0 < angle && turned1 >= angle ? (angle - turned0) / (turned1 - turned0) : -1.0;
    };
    if (const double f = crossing(kHalfPi); f >= 0) {
      result.metric[0] = x0 + f * (x1 - x0);  // advance
      result.metric[2] = y0 + f * (y1 - y0);  // transfer
    }
    if (const double f = crossing(kPi); f >= 0) result.metric[1] = y0 + f * (y1 - y0);
    if (turned1 >= 4.0 * kPi && turned1 < 6.0 * kPi) {
      if (steady_start_time < 0) steady_start_time = (i + 1) * world.dt();
      x_min = std::min(x_min, x1), x_max = std::max(x_max, x1);
      y_min = std::min(y_min, y1), y_max = std::max(y_max, y1);
      speed_sum += std::hypot(world.u(), world.v());
      ++speed_samples;
    }
    if (turned1 >= 6.0 * kPi) {
      result.metric[3] = 0.5 * ((x_max - x_min) + (y_max - y_min));
      result.yaw_rate = side * 2.0 * kPi / ((i + 1) * world.dt() - steady_start_time);
      result.speed = speed_sum / speed_samples;
      return result;
    }
  }
  return result;
}

TurningResult run_turning(const Model& model, double approach_speed, double yaw_rate,
                          const TrialProtocol& protocol) {
  return run_turning_at_push(model, std::min(1.0, push_for_speed(model, approach_speed)), yaw_rate,
                             protocol);
}

TurningResult run_turning_at_push(const Model& model, double push, double yaw_rate,
                                  const TrialProtocol& protocol) {
  const double target = std::fabs(yaw_rate);
  const double side = yaw_rate >= 0.0 ? 1.0 : -1.0;
  // Illinois regula falsi on r(turn) - target over turn in [0, 1]; r is monotone in turn.
  double a = 0.0, fa = -target;
  double b = 1.0, fb = steady_yaw_rate(model, push, 1.0) - target;
  double turn = 1.0;
  if (fb > 0.0) {
    int retained = 0;
    for (int iteration = 0; iteration < 40 && b - a > 1e-6; ++iteration) {
      turn = (a * fb - b * fa) / (fb - fa);
      const double f = steady_yaw_rate(model, push, turn) - target;
      if (std::fabs(f) < 1e-6 * target) break;
      if ((f > 0) == (fb > 0)) {
        b = turn, fb = f;
        if (retained == -1) fa *= 0.5;
        retained = -1;
      } else {
        a = turn, fa = f;
        if (retained == 1) fb *= 0.5;
        retained = 1;
      }
    }
  }
  return run_turning_with_commands(model, push, side * turn, protocol);
}

}  // namespace usv

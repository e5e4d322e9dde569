// Analysis helpers of an env, outside the step: the lidar's beams for viewers, the reachability
// of the reset distribution, and the rings' reach.
#include "env/env_impl.hpp"

#include <algorithm>

namespace usv {

int BatchEnv::num_beams() const { return impl_->env.lidar.beams; }

std::vector<float> BatchEnv::beam_angles() const {
  const detail::LidarModel& l = impl_->env.lidar;
  std::vector<float> angles(l.beams);
  for (int b = 0; b < l.beams; ++b) angles[b] = static_cast<float>(l.first_angle + b * l.spacing);
  return angles;
}

void BatchEnv::cast_beams(int world, float* ranges) const {
  const Impl& m = *impl_;
  detail::LidarScan scan = detail::make_scan(m.env.lidar);
  detail::cast_lidar(m.env.lidar, m.obstacles_of(world), m.state.hull_x[world],
                     m.state.hull_y[world], m.state.hull_psi[world], scan);
  std::copy(scan.ranges.begin(), scan.ranges.end(), ranges);
}

BatchEnv::ResetFeasibility BatchEnv::reset_feasibility(double speed, int samples) const {
  const Impl& m = *impl_;
  const detail::Feasibility f = detail::reset_feasibility(
      m.reset_context(), speed, m.env.spec.action_period, samples, m.env.seed);
  return ResetFeasibility{f.feasible_fraction, f.mean_detour, f.fallback_fraction};
}

std::vector<float> BatchEnv::ring_reach() const { return impl_->env.spec.ring_reach; }

}  // namespace usv

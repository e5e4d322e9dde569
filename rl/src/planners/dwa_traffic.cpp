// The DWA's traffic option (dwa.hpp DwaTraffic, docs/dwa.md#traffic): the vessels of the target
// list, predicted at constant velocity over the roll-outs, as moving outlines of their hull boxes.
#include "usvrl/planners/dwa.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl {
namespace {

// Outline points are at most this far apart along the hull box's edges. The gap to the box
// between two points is under the gap to them by at most spacing^2 / (8 gap): 5 mm at 1 m.
constexpr double kOutlineSpacing = 0.2;  // [m]

}  // namespace

void DwaPlanner::reserve_traffic() {
  // the largest hull the traffic draws, as points along its box: corners and edges
  const double a = traffic_hull_.half_length, b = traffic_hull_.half_beam;
  const int along = std::max(1, static_cast<int>(std::ceil(2 * a / kOutlineSpacing)));
  const int across = std::max(1, static_cast<int>(std::ceil(2 * b / kOutlineSpacing)));
  outline_x_.clear();
  outline_y_.clear();
  for (int i = 0; i <= along; ++i) {
    const double x = -a + 2 * a * i / along;
    for (const double y : {-b, b}) {
      outline_x_.push_back(static_cast<float>(x));
      outline_y_.push_back(static_cast<float>(y));
    }
  }
  for (int j = 1; j < across; ++j) {
    const double y = -b + 2 * b * j / across;
    for (const double x : {-a, a}) {
      outline_x_.push_back(static_cast<float>(x));
      outline_y_.push_back(static_cast<float>(y));
    }
  }
  for (ThreadScratch& t : thread_scratch_) {
    t.vessels.resize(kMaxTrafficVessels);
    for (MovingOutline& m : t.vessels) {
      m.points.x.reserve(outline_x_.size());
      m.points.y.reserve(outline_y_.size());
    }
  }
}

void DwaPlanner::prepare_traffic(const TrafficTarget* targets, int count,
                                 ThreadScratch& scratch) const {
  scratch.num_vessels = 0;
  // the lidar's returns of the reported vessels go: the roll-outs meet each vessel where it will
  // be, not a stationary copy where it is now
  BodyPoints& p = scratch.points;
  const int kept = drop_target_returns(targets, count, kTargetReturnTolerance, p.x.data(),
                                       p.y.data(), static_cast<int>(p.x.size()));
  p.x.resize(kept);
  p.y.resize(kept);
  // a vessel that cannot come within the clearance cap of any roll-out is left out
  const double own_reach = std::hypot(half_length_, half_beam_);
  const double bound = std::hypot(traffic_hull_.half_length, traffic_hull_.half_beam);
  const double horizon = horizon_steps_ * period_;
  for (int i = 0; i < count; ++i) {
    const TrafficTarget& t = targets[i];
    const double closing = (top_speed_ + std::hypot(t.vx, t.vy)) * horizon;
    if (std::hypot(t.x, t.y) - bound - closing > settings_.clearance_cap + own_reach) continue;
    MovingOutline& m = scratch.vessels[scratch.num_vessels++];
    m.points.x.clear();
    m.points.y.clear();
    for (std::size_t k = 0; k < outline_x_.size(); ++k) {
      const float ox = outline_x_[k], oy = outline_y_[k];
      m.points.x.push_back(t.x + t.cos_yaw * ox - t.sin_yaw * oy);
      m.points.y.push_back(t.y + t.sin_yaw * ox + t.cos_yaw * oy);
    }
    m.vx = t.vx;
    m.vy = t.vy;
  }
}

float DwaPlanner::gap_to_traffic(const ThreadScratch& scratch, double t, Real x, Real y,
                                 Real psi) const {
  // constant velocity: the hull at (x, y) at time t against the outline moved by v t is the
  // hull moved by -v t against the outline now (the fan's direction does not change)
  float gap = static_cast<float>(settings_.clearance_cap);
  for (int i = 0; i < scratch.num_vessels; ++i) {
    const MovingOutline& m = scratch.vessels[i];
    const Real hx = static_cast<Real>(x - m.vx * t), hy = static_cast<Real>(y - m.vy * t);
    gap = std::min(gap, gap_to_points(m.points, hx, hy, psi));
  }
  // the vessels' own margin on top of the hull's: a vessel's course may change within the horizon
  return gap - static_cast<float>(settings_.traffic.margin);
}

}  // namespace usv::rl

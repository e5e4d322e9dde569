// The pure-pursuit tracker and steering law (usvrl/nav/pure_pursuit.hpp).
#include "usvrl/nav/pure_pursuit.hpp"

#include "usv/real.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::nav {

double look_ahead(const PursuitSettings& s, double u) {
  return std::clamp(s.look_ahead_min + s.look_ahead_gain * u, s.look_ahead_min, s.look_ahead_max);
}

PathTracker::PathTracker(std::vector<polygon::Point> path, PursuitSettings settings)
    : path_(std::move(path)), settings_(settings) {
  cumulative_.assign(1, 0.0);
  for (std::size_t k = 1; k < path_.size(); ++k) {
    cumulative_.push_back(cumulative_.back() +
                          std::hypot(path_[k].x - path_[k - 1].x, path_[k].y - path_[k - 1].y));
  }
  last_.target = path_.front();
}

polygon::Point PathTracker::point_at(double s) const {
  if (path_.size() == 1 || s <= 0) return path_.front();
  if (s >= length()) return path_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t k = static_cast<std::size_t>(it - cumulative_.begin());  // s < cumulative_[k]
  const double span = cumulative_[k] - cumulative_[k - 1];
  const double t = span > 0 ? (s - cumulative_[k - 1]) / span : 0.0;
  return {path_[k - 1].x + t * (path_[k].x - path_[k - 1].x),
          path_[k - 1].y + t * (path_[k].y - path_[k - 1].y)};
}

const TrackPoint& PathTracker::update(double x, double y, double u) {
  // the nearest point of the segments from the progress's on, up to the window's end
  // (only those: the path's far end may pass nearer, and must not pull the progress to it)
  const int segments = static_cast<int>(path_.size()) - 1;
  double best_distance = std::hypot(x - path_.front().x, y - path_.front().y);  // one point
  double best_s = 0;
  int best_segment = 0;
  if (segments > 0) best_distance = INFINITY;
  const double window_end = last_.progress + settings_.search_window;
  for (int k = segment_; k < segments && cumulative_[k] <= window_end; ++k) {
    const polygon::Point a = path_[k], b = path_[k + 1];
    const double ex = b.x - a.x, ey = b.y - a.y, span_sq = ex * ex + ey * ey;
    double t = span_sq > 0 ? ((x - a.x) * ex + (y - a.y) * ey) / span_sq : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double distance = std::hypot(x - (a.x + t * ex), y - (a.y + t * ey));
    if (distance < best_distance) {
      best_distance = distance;
      best_s = cumulative_[k] + t * std::sqrt(span_sq);
      best_segment = k;
    }
  }
  // never back: the progress and the target keep their furthest values
  if (best_s >= last_.progress) {
    last_.progress = best_s;
    segment_ = best_segment;
  }
  last_.cross_track = best_distance;
  last_.target_progress = std::min(
      length(), std::max(last_.target_progress, last_.progress + look_ahead(settings_, u)));
  last_.target = point_at(last_.target_progress);
  last_.at_end = last_.target_progress >= length();
  return last_;
}

JetCommand pursuit_command(const PursuitSettings& s, double x, double y, double heading, double u,
                           polygon::Point target) {
  const double dx = target.x - x, dy = target.y - y;
  const double distance = std::hypot(dx, dy);
  const double alpha = std::remainder(std::atan2(dy, dx) - heading, 2 * kPi);
  JetCommand command;
  command.push = s.push;
  if (distance < 1e-9) return command;
  if (std::fabs(alpha) > 0.5 * kPi) {
    command.turn = alpha > 0 ? 1.0 : -1.0;
    return command;
  }
  const double curvature = 2 * std::sin(alpha) / distance;
  const double yaw_rate = std::max(u, s.min_speed) * curvature;
  command.turn = std::clamp(yaw_rate / s.yaw_rate_per_turn, -1.0, 1.0);
  return command;
}

}  // namespace usv::rl::nav

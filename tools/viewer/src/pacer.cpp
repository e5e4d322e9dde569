// Real-time pacing (usvviewer/pacer.hpp).
#include "usvviewer/pacer.hpp"

#include <thread>

namespace usv::viewer {

void Pacer::wait_until(double sim_time) {
  if (!real_time_) return;
  const Clock::time_point now = Clock::now();
  if (!anchored_) {
    anchored_ = true;
    anchor_wall_ = now;
    anchor_sim_ = sim_time;
    return;
  }
  const auto target =
      anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>((sim_time - anchor_sim_) / speed_));
  if (now > target + std::chrono::milliseconds(250)) {
    anchor_wall_ = now;
    anchor_sim_ = sim_time;
    return;
  }
  std::this_thread::sleep_until(target);
}

void Pacer::set_speed(double speed, double sim_time) {
  speed_ = speed;
  anchored_ = true;
  anchor_wall_ = Clock::now();
  anchor_sim_ = sim_time;
}

}  // namespace usv::viewer

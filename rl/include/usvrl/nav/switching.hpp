#pragma once
/// @file switching.hpp
/// The switching hybrid's rule (issue 14, item 4): pure pursuit in open water, the policy while
/// the lidar shows an obstacle inside the switching range, held a little after the last return
/// so that an obstacle flickering at the edge of a sector does not toggle the helm every step.

namespace usv::rl::nav {

/// The nearest return [m] in one world's noise-free pooled ranges `features` [rings x sectors]
/// (BatchEnv::true_features), counting a sector only when it is short of its ring's reach
/// `ring_reach` [rings] (a downward ring's beams beyond it meet the water); +inf when none.
double nearest_return(const float* features, int rings, int sectors, const float* ring_reach);

/// Per world: whether the policy has the helm.
class SwitchingRule {
 public:
  /// `range` [m]; `hold_steps` actions the policy keeps the helm after the last near return.
  SwitchingRule(double range, int hold_steps) : range_(range), hold_steps_(hold_steps) {}
  /// Advances one action with the nearest return `nearest` [m]; true: the policy drives it.
  bool policy_drives(double nearest) {
    steps_clear_ = nearest < range_ ? 0 : steps_clear_ + 1;
    return steps_clear_ <= hold_steps_;
  }

 private:
  double range_;
  int hold_steps_;
  int steps_clear_ = 1 << 30;  // actions since the last return inside the range
};

}  // namespace usv::rl::nav

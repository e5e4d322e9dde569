#pragma once
/// @file navigation_settings.hpp
/// The settings of a mission run (`usv navigate`, docs/navigation.md#usv-navigate): which
/// controller drives, the tracker's look-ahead, when to replan, when the switching hybrid hands
/// the helm to the policy, and how long a mission may take. The defaults were chosen by
/// measurement on random charts (docs/navigation.md#tuning), never on the harbour.

#include "usvrl/nav/occupancy_grid.hpp"
#include "usvrl/nav/pure_pursuit.hpp"

#include <optional>
#include <string>

namespace usv::rl::nav {

/// Who drives toward the local target.
enum class ControllerKind {
  kPolicy,     // the paper's (Sec. 4.3): the DRL policy, always
  kPursuit,    // the pure-pursuit law alone (no policy)
  kSwitching,  // pursuit in open water, the policy while the lidar sees an obstacle near
};

const char* controller_name(ControllerKind kind);
/// "policy", "pursuit" or "switching"; nothing for another name.
std::optional<ControllerKind> parse_controller(const std::string& name);

struct NavigationSettings {
  ControllerKind controller = ControllerKind::kPolicy;
  GridSettings grid;             // the planner's raster of the chart
  PursuitSettings pursuit;       // look-ahead of the local targets, and the pursuit law
  double replan_distance = 8.0;  // [m] cross-track distance that triggers a new plan
  double replan_interval = 2.0;  // [s] at least this long between two plans of one mission
  /// [m] the switching hybrid hands the helm to the policy while the noise-free lidar shows a
  /// return nearer than this, and keeps it `switching_hold` after the last one
  double switching_range = 6.0;
  double switching_hold = 3.0;  // [s]
  /// A mission is lost when it has not arrived after budget_factor x (planned path / top speed)
  /// + budget_extra: the step limit of Sec. 4.2 scaled to the voyage.
  double budget_factor = 3.0;   // [-]
  double budget_extra = 120.0;  // [s]
};

}  // namespace usv::rl::nav

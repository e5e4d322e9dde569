#pragma once
/// @file replay_view.hpp
/// `usv view --replay FILE`: a mission of `usv navigate --record` played again in the viewer,
/// the boat followed in a window of the chart, its local target as the goal, with pause, single
/// step and speed (docs/navigation.md#replay). The mission's world is rebuilt from the files
/// the replay names and driven with the recorded targets and actions.

#include "usvviewer/session.hpp"

#include "usv/env.hpp"

#include <string>

namespace usv::viewer {

struct ReplayViewOptions {
  std::string replay;  // file of usv navigate --record
  double window = 40;  // [m] side of the square shown around the boat
  SessionOptions session;
};

struct ReplayViewSummary {
  int steps = 0;                     // actions replayed
  Outcome outcome = Outcome::kNone;  // of the replayed episode (kNone: the budget ended it)
  Outcome recorded = Outcome::kNone;
  double max_pose_error = 0;  // [m] replayed against recorded poses
};

/// Runs until the replay ends or the user quits; InputError for a bad file or no display.
ReplayViewSummary run_replay_view(const ReplayViewOptions& options);

}  // namespace usv::viewer

#pragma once
/// @file mission_record.hpp
/// What a mission run keeps of each mission (usv navigate's counts, tables, picture and replay):
/// its outcome, lengths and times, and decimated tracks for the picture.

#include "usvrl/nav/missions.hpp"

#include "usv/env.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace usv::rl::nav {

/// The closest the boat came to an uncharted obstacle of its world.
struct Encounter {
  double gap = INFINITY;      // [m] hull centre to the obstacle's footprint
  polygon::Point at;          // [m] where the boat was
  ChartObstacle obstacle;     // as in the file (a drum may have drifted since)
  bool under_policy = false;  // the policy had the helm then
};

struct MissionRecord {
  ChartMission mission;
  Outcome outcome = Outcome::kNone;  // kSuccess, kCollision, kLost (or kDiverged)
  std::int32_t steps = 0;            // actions taken
  double time = 0;                   // [s] steps x action period
  double driven_path = 0;            // [m] the hull's path
  double planned_path = 0;           // [m] the first plan's length
  std::int32_t policy_steps = 0;     // actions chosen by the policy
  std::int32_t replans = 0, failed_replans = 0;
  double planning_seconds = 0;  // [s] wall-clock of its plans (first included)
  // a collision's obstacle (EpisodeRecord's chart fields): index in ChartSpec::obstacles (-1 for
  // a drawn one), its ChartKind, 1 charted / 0 uncharted / -1 none
  std::int32_t collision_chart_obstacle = -1;
  std::int32_t collision_chart_kind = -1;
  std::int8_t collision_charted = -1;
  Encounter closest_uncharted;          // of all the world's uncharted obstacles
  std::int32_t uncharted_on_path = 0;   // uncharted obstacles on the first plan (encounters.hpp)
  Encounter on_path;                    // the closest pass of those
  std::vector<polygon::Point> planned;  // [m] the first plan's waypoints
  std::vector<polygon::Point> track;    // [m] the hull every track interval, and at the end
  std::vector<polygon::Point> targets;  // [m] the local target every target interval
};

}  // namespace usv::rl::nav

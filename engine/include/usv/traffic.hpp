#pragma once
/// @file traffic.hpp
/// Other vessels that move (docs/traffic.md): a scenario's `[traffic]` section lists entries of
/// vessels, each drawn per world and episode from the counter-based key, as hulls (boxes) that
/// every lidar ring sees and the hull collides with, driven by one of three motion models.

#include "usv/generator.hpp"

#include <string>
#include <vector>

namespace usv {

enum class TrafficMotion {
  kTrack,          // constant velocity, or a polyline of timed waypoints (an AIS-like replay)
  kRuleFollowing,  // keeps course and speed as stand-on; as give-way turns to starboard, returns
  kPolicy,         // another USV driven by a frozen policy (self-play)
};

/// Where an entry's vessels start. An encounter is placed as the Imazu problem places its
/// targets: relative to the boat's start and its course to the goal, so that the target would
/// meet the boat at a common point if both held course and speed.
enum class TrafficPlacement {
  kEncounter,  // relative: course, speed, time to the meeting point, offset there
  kAbsolute,   // a start pose and speed in the world frame
  kWaypoints,  // timed waypoints in the world frame
};

/// A timed waypoint of a track: the vessel is at (x, y) at time t of the episode.
struct TrafficWaypoint {
  double t = 0;         // [s]
  double x = 0, y = 0;  // [m]
};

/// One `[[traffic.vessels]]` entry: `count` vessels drawn alike. Ranges are drawn uniformly per
/// vessel and episode; min == max is a fixed value.
struct TrafficVesselSpec {
  TrafficMotion motion = TrafficMotion::kTrack;
  TrafficPlacement placement = TrafficPlacement::kEncounter;
  CountRange count{1, 1};  // [-] vessels of this entry per episode
  Range length{2.0, 2.0};  // [m] hull box along the heading
  Range beam{0.8, 0.8};    // [m] across
  Range height{1.0, 1.0};  // [m] top above the water
  Range speed{1.0, 1.0};   // [m/s] through the water, along the heading
  bool drift = false;      // its ground velocity adds the world's current
  // kEncounter: COLREG convention, clockwise from the boat's course (starboard positive)
  Range relative_course{0, 0};  // [rad] the target's course from the boat's, 3.14 = head-on
  Range meet_time{20, 20};      // [s] when both reach the meeting point on their courses
  Range meet_offset{0, 0};      // [m] the target then this far to the boat's starboard
  // kAbsolute: the engine's convention, counter-clockwise from +x
  double x = 0, y = 0;  // [m]
  double heading = 0;   // [rad]
  // kWaypoints (at least two; times strictly increasing; past the last the vessel holds its
  // last leg's velocity)
  std::vector<TrafficWaypoint> waypoints;
  // kRuleFollowing
  double turn_rate = 0.2617993877991494;      // [rad/s] most rate of turn (15 deg/s)
  double give_way_turn = 0.6108652381980153;  // [rad] starboard alteration as give-way (35 deg)
  // kPolicy: another boat of the scenario's own vessel model, steered by a frozen policy
  // (usv/traffic_pilot.hpp); its hull box is the model's, its goal on its start heading
  std::string policy;        // the policy file, resolved relative to the scenario file
  std::string policy_where;  // "<file>:<line>: traffic.vessels.policy", for a reader's refusal
  double goal_distance = 0;  // [m] to its goal; 0: twice its way to the meeting point
};

/// A scenario's `[traffic]` section.
struct TrafficSpec {
  /// [m/s] the boat's speed that places an encounter's meeting point along its course.
  double own_speed = 1.0;
  /// [m] a rule-following vessel classifies the encounter once the boat is this near.
  double detection_range = 50.0;
  /// [m] a drawn vessel starts at least this far from the boat's start (redrawn otherwise).
  double min_start_range = 3.0;
  /// [s] with `common_meet_time`, one meeting time drawn per episode for every encounter-placed
  /// vessel (their own `meet_time` unused): all converge on the boat's course at once, the Imazu
  /// construction drawn at random.
  bool common_meet_time = false;
  Range meet_time{0, 0};
  std::vector<TrafficVesselSpec> vessels;

  /// Most vessels of one world.
  int capacity() const {
    int n = 0;
    for (const TrafficVesselSpec& v : vessels) n += v.count.max;
    return n;
  }
};

/// Most traffic vessels of one world.
inline constexpr int kMaxTrafficVessels = 32;

}  // namespace usv

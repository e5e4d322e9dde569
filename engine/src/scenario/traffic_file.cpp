// The [traffic] section of a scenario file (docs/scenario-format.md#traffic-optional). A vessel
// entry is placed by the keys it has: `waypoints`, or `x_m`/`y_m`/`heading_deg`, or else an
// encounter relative to the boat (`relative_course_deg`, `meet_time_s`, `meet_offset_m`).
#include "scenario/traffic_file.hpp"

#include "scenario/generator_file.hpp"

#include "usv/error.hpp"
#include "usv/geometry.hpp"

#include <cmath>
#include <filesystem>
#include <string>

namespace usv::detail {
namespace {

constexpr double kFar = 1e5;  // [m] coordinate bound

TrafficMotion read_motion(TomlFields& t) {
  const std::string motion = t.string_or("motion", "track");
  if (motion == "track") return TrafficMotion::kTrack;
  if (motion == "rule_following") return TrafficMotion::kRuleFollowing;
  if (motion == "policy") return TrafficMotion::kPolicy;
  t.fail("motion", "'" + motion + "' unknown (track, rule_following, policy)");
}

void read_waypoints(TomlFields& t, const ScenarioSpec& s, TrafficVesselSpec& v) {
  v.placement = TrafficPlacement::kWaypoints;
  const auto rows = t.row_list("waypoints", 3, 2, -kFar, kFar, "a waypoint [t_s, x_m, y_m]");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TrafficWaypoint p{rows[i][0], rows[i][1], rows[i][2]};
    const std::string name = "waypoint " + std::to_string(i);
    if (p.t < 0) t.fail("waypoints", name + ": time " + std::to_string(p.t) + " s is negative");
    if (i > 0 && p.t <= v.waypoints.back().t) {
      t.fail("waypoints", name + ": time " + std::to_string(p.t) +
                              " s does not come after the one before (" +
                              std::to_string(v.waypoints.back().t) + " s)");
    }
    if (p.x < 0 || p.x > s.arena_width || p.y < 0 || p.y > s.arena_height) {
      t.fail("waypoints", name + ": (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                              ") m lies outside the arena (" + std::to_string(s.arena_width) +
                              " x " + std::to_string(s.arena_height) + " m)");
    }
    v.waypoints.push_back(p);
  }
  const TrafficWaypoint& a = v.waypoints[0];
  const TrafficWaypoint& b = v.waypoints[1];
  if (a.t > 0) t.fail("waypoints", "the first waypoint's time must be 0 (where the vessel starts)");
  v.x = a.x, v.y = a.y, v.heading = std::atan2(b.y - a.y, b.x - a.x);
}

void read_placement(TomlFields& t, const ScenarioSpec& s, bool common_meet, TrafficVesselSpec& v) {
  const bool waypoints = t.has("waypoints"), absolute = t.has("x_m") || t.has("y_m");
  if (waypoints && absolute) t.fail("x_m", "a vessel has waypoints or a start pose, not both");
  if (waypoints) return read_waypoints(t, s, v);
  if (absolute) {
    v.placement = TrafficPlacement::kAbsolute;
    v.x = t.number("x_m", -kFar, kFar);
    v.y = t.number("y_m", -kFar, kFar);
    v.heading = t.number("heading_deg", -360.0, 360.0) * kDegree;
    return;
  }
  v.placement = TrafficPlacement::kEncounter;
  if (!t.has("relative_course_deg")) {
    t.fail("relative_course_deg",
           "missing: a vessel needs waypoints, a start pose (x_m, y_m, heading_deg) or an "
           "encounter (relative_course_deg, meet_time_s, meet_offset_m)");
  }
  v.relative_course = read_range(t, "relative_course_deg", {}, -360.0, 360.0, kDegree);
  if (common_meet && t.has("meet_time_s")) {
    t.fail("meet_time_s", "the section's traffic.meet_time_s is every encounter's meeting time");
  }
  v.meet_time = read_range(t, "meet_time_s", v.meet_time, 0.0, 1e4);
  v.meet_offset = read_range(t, "meet_offset_m", v.meet_offset, -1e3, 1e3);
}

// Where a fixed-pose vessel starts, its hull must be clear of the file's obstacles.
void check_clear_start(TomlFields& t, const ScenarioSpec& s, const TrafficVesselSpec& v) {
  if (v.placement == TrafficPlacement::kEncounter) return;
  const double reach = 0.5 * std::hypot(v.length.max, v.beam.max);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    const bool box = is_box(o.kind);
    const double gap = geometry::footprint_gap<double>(
        o.kind, o.radius, 0.5 * o.length, 0.5 * o.width, box ? std::cos(o.yaw) : 1.0,
        box ? std::sin(o.yaw) : 0.0, v.x - o.x, v.y - o.y);
    if (gap < reach) {
      t.fail(v.placement == TrafficPlacement::kWaypoints ? "waypoints" : "x_m",
             "the vessel starts at (" + std::to_string(v.x) + ", " + std::to_string(v.y) +
                 ") m inside obstacle " + std::to_string(i) + " (gap " + std::to_string(gap) +
                 " m < its half diagonal " + std::to_string(reach) + " m)");
    }
  }
}

// A policy vessel is a second boat of the scenario's vessel model: its hull is the model's.
void refuse_hull_keys(const TomlFields& t) {
  for (const char* key : {"length_m", "beam_m", "height_m"}) {
    if (t.has(key)) {
      t.fail(key,
             "a policy vessel is a boat of the scenario's vessel model: its hull is the "
             "model's ([vessel])");
    }
  }
}

void read_policy_vessel(TomlFields& t, const std::string& base_dir, TrafficVesselSpec& v) {
  const std::string file = t.string("policy");
  v.policy_where = t.locate("policy");
  v.policy = std::filesystem::path(file).is_absolute()
                 ? file
                 : (std::filesystem::path(base_dir) / file).string();
  if (v.placement == TrafficPlacement::kWaypoints) {
    t.fail("waypoints", "a policy vessel steers itself: it takes a start, not waypoints");
  }
  if (v.placement == TrafficPlacement::kAbsolute && !t.has("goal_distance_m")) {
    t.fail("goal_distance_m",
           "missing: a policy vessel placed by its pose needs the distance to its goal ahead");
  }
  v.goal_distance = t.number_or("goal_distance_m", 0.0, 0.0, 1e4);
}

TrafficVesselSpec read_vessel(TomlFields t, const ScenarioSpec& s, const std::string& base_dir,
                              bool common_meet) {
  TrafficVesselSpec v;
  v.motion = read_motion(t);
  const auto [lo, hi] = t.integer_range_or("count", {1, 1}, 0, kMaxTrafficVessels);
  v.count = CountRange{static_cast<int>(lo), static_cast<int>(hi)};
  if (v.motion == TrafficMotion::kPolicy) {
    refuse_hull_keys(t);
  } else {
    v.length = read_range(t, "length_m", v.length, 0.1, 400.0);
    v.beam = read_range(t, "beam_m", v.beam, 0.05, 100.0);
    v.height = read_range(t, "height_m", v.height, 0.05, 50.0);
  }
  v.speed = read_range(t, "speed_mps", v.speed, 0.0, 20.0);
  v.drift = t.boolean_or("drift", false);
  read_placement(t, s, common_meet, v);
  if (v.motion == TrafficMotion::kRuleFollowing) {
    if (v.placement == TrafficPlacement::kWaypoints) {
      t.fail("waypoints", "a rule_following vessel keeps a course, not waypoints");
    }
    v.turn_rate = t.number_or("turn_rate_deg_s", v.turn_rate / kDegree, 0.1, 180.0) * kDegree;
    v.give_way_turn =
        t.number_or("give_way_turn_deg", v.give_way_turn / kDegree, 30.0, 90.0) * kDegree;
  }
  if (v.motion == TrafficMotion::kPolicy) read_policy_vessel(t, base_dir, v);
  if (v.placement == TrafficPlacement::kWaypoints && t.has("speed_mps")) {
    t.fail("speed_mps", "a waypoint track's speed is its waypoints'");
  }
  if (v.placement == TrafficPlacement::kWaypoints && v.drift) {
    t.fail("drift", "a waypoint track is over ground (a replay): it does not drift");
  }
  check_clear_start(t, s, v);
  t.finish();
  return v;
}

}  // namespace

TrafficSpec read_traffic(TomlFields t, const ScenarioSpec& s, const std::string& base_dir) {
  TrafficSpec traffic;
  traffic.own_speed = t.number_or("own_speed_mps", traffic.own_speed, 0.05, 20.0);
  traffic.detection_range = t.number_or("detection_range_m", traffic.detection_range, 1.0, 1e4);
  traffic.min_start_range = t.number_or("min_start_range_m", traffic.min_start_range, 0.0, 1e3);
  traffic.common_meet_time = t.has("meet_time_s");
  traffic.meet_time = read_range(t, "meet_time_s", traffic.meet_time, 0.0, 1e4);
  for (TomlFields& v : t.table_array("vessels")) {
    traffic.vessels.push_back(read_vessel(v, s, base_dir, traffic.common_meet_time));
  }
  if (traffic.vessels.empty()) t.fail("vessels", "missing: at least one [[traffic.vessels]]");
  if (traffic.capacity() > kMaxTrafficVessels) {
    t.fail("vessels", "up to " + std::to_string(traffic.capacity()) +
                          " vessels per world, at most " + std::to_string(kMaxTrafficVessels));
  }
  t.finish();
  return traffic;
}

}  // namespace usv::detail

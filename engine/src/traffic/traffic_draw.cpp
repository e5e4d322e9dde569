// Drawing a world's traffic at an episode's start (docs/traffic.md#placement): sizes, speeds and
// placements from the (seed, world, episode) key, each vessel clear of the layout and the boat.
#include "traffic/traffic.hpp"

#include "usv/error.hpp"
#include "usv/fast_math.hpp"
#include "usv/rng.hpp"

#include <cmath>

namespace usv::detail {
namespace {

constexpr int kPlacementDraws = 16;

double draw(Rng& rng, const Range& r) { return r.min == r.max ? r.min : rng.uniform(r.min, r.max); }

int draw_count(Rng& rng, const CountRange& c) {
  if (c.min == c.max) return c.min;
  return c.min + static_cast<int>(rng.next_u32() % static_cast<std::uint32_t>(c.max - c.min + 1));
}

struct Placed {
  double x, y, heading, speed;
  double ahead;  // [m] a policy vessel's way to its goal by default: twice its way to the meeting
};

// The Imazu construction: on their courses the boat (at own_speed) and the target would both be
// at the meeting point after meet_time, the target meet_offset to the boat's starboard there;
// `common` >= 0 is the episode's one meeting time of every encounter.
Placed place_encounter(const TrafficSpec& t, const TrafficVesselSpec& v, Rng& rng,
                       const TrafficFrame& f, double speed, double common) {
  const double time = common >= 0 ? common : draw(rng, v.meet_time);
  const double relative = draw(rng, v.relative_course);
  const double offset = draw(rng, v.meet_offset);
  const double c = f.course, course = f.course - relative;  // clockwise to the engine's CCW
  const double meet_x = f.x + t.own_speed * time * std::cos(c) + offset * std::sin(c);
  const double meet_y = f.y + t.own_speed * time * std::sin(c) - offset * std::cos(c);
  return Placed{meet_x - speed * time * std::cos(course), meet_y - speed * time * std::sin(course),
                course, speed, 2 * speed * time};
}

Placed place(const TrafficSpec& t, const TrafficVesselSpec& v, Rng& rng, const TrafficFrame& f,
             double common) {
  if (v.placement == TrafficPlacement::kWaypoints) {
    const TrafficWaypoint& a = v.waypoints[0];
    const TrafficWaypoint& b = v.waypoints[1];
    return Placed{a.x, a.y, v.heading, std::hypot(b.x - a.x, b.y - a.y) / (b.t - a.t), 0};
  }
  const double speed = draw(rng, v.speed);
  if (v.placement == TrafficPlacement::kAbsolute) return Placed{v.x, v.y, v.heading, speed, 0};
  return place_encounter(t, v, rng, f, speed, common);
}

ObstacleShape draw_hull(Rng& rng, const TrafficVesselSpec& v) {
  const double length = draw(rng, v.length), beam = draw(rng, v.beam);
  return ObstacleShape{ObstacleKind::kVessel,
                       0,
                       static_cast<Real>(0.5 * length),
                       static_cast<Real>(0.5 * beam),
                       static_cast<Real>(draw(rng, v.height)),
                       static_cast<Real>(0.5 * std::hypot(length, beam))};
}

bool clear_of(const ObstacleView& obstacles, const ObstacleShape& hull, Real x, Real y) {
  for (int i = 0; i < obstacles.count; ++i) {
    const Real gap =
        footprint_gap(obstacles.shapes[i], obstacles.x[i], obstacles.y[i], obstacles.yaw[i], x, y);
    if (gap < hull.bound_radius) return false;
  }
  return true;
}

// Clear of the boat's start, the layout and the vessels placed before it.
bool clear(const TrafficSpec& t, const ObstacleView& layout, const ObstacleView& placed,
           const TrafficFrame& f, const ObstacleShape& hull, const Placed& p) {
  const Real x = static_cast<Real>(p.x), y = static_cast<Real>(p.y);
  if (std::hypot(p.x - f.x, p.y - f.y) < t.min_start_range + hull.bound_radius) return false;
  return clear_of(layout, hull, x, y) && clear_of(placed, hull, x, y);
}

}  // namespace

TrafficModel compile_traffic(const ScenarioSpec& scenario, double action_period) {
  TrafficModel m;
  m.spec = *scenario.traffic;
  m.capacity = m.spec.capacity();
  m.dt = static_cast<Real>(action_period);
  m.rules.own_length = scenario.vessel.hull.length;
  m.rules.detection_range = m.spec.detection_range;
  const HullSpec& hull = scenario.vessel.hull;
  m.boat = ObstacleShape{ObstacleKind::kVessel,
                         0,
                         static_cast<Real>(0.5 * hull.length),
                         static_cast<Real>(0.5 * hull.beam),
                         static_cast<Real>(hull.height),
                         static_cast<Real>(0.5 * std::hypot(hull.length, hull.beam))};
  for (const TrafficVesselSpec& v : m.spec.vessels) {
    m.first_lane.push_back(m.pilot_lanes);
    if (v.motion == TrafficMotion::kPolicy) m.pilot_lanes += v.count.max;
  }
  if (scenario.obstacles.size() + m.capacity +
          (scenario.generator ? scenario.generator->capacity() : 0) >
      static_cast<std::size_t>(kMaxWorldObstacles)) {
    throw InputError(scenario.source + ": traffic: " + std::to_string(m.capacity) +
                     " vessels and the layout exceed the " + std::to_string(kMaxWorldObstacles) +
                     " obstacles a world holds");
  }
  return m;
}

int draw_traffic(const TrafficModel& m, std::uint64_t seed, std::uint32_t key,
                 std::uint32_t episode, const TrafficFrame& frame, const ObstacleView& layout,
                 int limit, const TrafficSlots& out) {
  Rng rng(seed, key, episode, 0, RngStream::kTraffic);
  // drawn only where the file asks for it, so that every other file's draws stay as they were
  const double common = m.spec.common_meet_time ? draw(rng, m.spec.meet_time) : -1.0;
  int n = 0;
  for (std::size_t e = 0; e < m.spec.vessels.size(); ++e) {
    const TrafficVesselSpec& v = m.spec.vessels[e];
    const int count = draw_count(rng, v.count);
    const bool piloted = v.motion == TrafficMotion::kPolicy;
    for (int j = 0; j < count; ++j) {
      if (n == limit) return n;
      const ObstacleShape hull = piloted ? m.boat : draw_hull(rng, v);
      bool placed = false;
      Placed p{};
      for (int attempt = 0; attempt < kPlacementDraws && !placed; ++attempt) {
        p = place(m.spec, v, rng, frame, common);
        const ObstacleView before{out.obstacles.shapes, out.obstacles.x, out.obstacles.y,
                                  out.obstacles.yaw, n};
        placed = clear(m.spec, layout, before, frame, hull, p);
      }
      if (!placed) continue;
      out.obstacles.shapes[n] = hull;
      out.obstacles.x[n] = static_cast<Real>(p.x);
      out.obstacles.y[n] = static_cast<Real>(p.y);
      out.obstacles.yaw[n] = math::wrap_angle<Real>(static_cast<Real>(p.heading));
      const Real heading = out.obstacles.yaw[n];
      out.vx[n] = static_cast<Real>(p.speed) * std::cos(heading);
      out.vy[n] = static_cast<Real>(p.speed) * std::sin(heading);
      const double ahead = v.goal_distance > 0 ? v.goal_distance : p.ahead;
      out.vessels[n] = TrafficVessel{static_cast<Real>(p.speed),
                                     heading,
                                     heading,
                                     static_cast<Real>(p.x + ahead * std::cos(p.heading)),
                                     static_cast<Real>(p.y + ahead * std::sin(p.heading)),
                                     static_cast<std::int32_t>(e),
                                     v.motion,
                                     TrafficMode::kCruise,
                                     colregs::Encounter::kNone,
                                     static_cast<std::int8_t>(piloted ? m.first_lane[e] + j : -1),
                                     0};
      ++n;
    }
  }
  return n;
}

}  // namespace usv::detail

#pragma once
// Traffic vessels of one world (docs/traffic.md): drawn at an episode's start from the
// counter-based key into the world's obstacle slots, where the lidar and the hull contact see
// them as boxes, and moved once per action period by their motion model.

#include "geometry/shapes.hpp"
#include "tasks/layout.hpp"

#include "usv/colregs.hpp"
#include "usv/traffic.hpp"

#include <cstdint>

namespace usv::detail {

/// A rule-following vessel's state machine (docs/traffic.md#motion-models).
enum class TrafficMode : std::uint8_t {
  kCruise,   // on its course, the boat not yet met
  kStandOn,  // keeps course and speed until the boat has passed
  kGiveWay,  // turned to starboard until the boat has passed
  kReturn,   // back to its course; then cruising, the encounter done
  kDone,
};

/// One vessel's motion state besides its pose, which lives in the world's obstacle slot (a
/// policy vessel's dynamics state lives in its pilot lane, docs/traffic.md#policy-vessels).
struct TrafficVessel {
  Real speed;               // [m/s] through the water, along the heading
  Real course;              // [rad] its own course, CCW from +x
  Real steer;               // [rad] the course it turns toward now
  Real goal_x, goal_y;      // [m] a policy vessel's goal
  std::int32_t entry;       // its [[traffic.vessels]] entry
  TrafficMotion motion;     // of the entry
  TrafficMode mode;         // rule-following; a policy vessel kDone once arrived or collided
  colregs::Encounter role;  // rule-following: its own role, latched at detection
  std::int8_t lane;         // a policy vessel's pilot lane in its world, else -1
  std::uint8_t pad;         // zeroed: the struct is hashed bytewise
};

/// The compiled `[traffic]` section: the spec and the step's constants.
struct TrafficModel {
  TrafficSpec spec;
  int capacity = 0;       // vessel slots per world
  Real dt = 0;            // [s] action period
  colregs::Params rules;  // the boat's encounter scoring (its hull length)
  ObstacleShape boat{};   // the boat's hull box: a policy vessel's, and the boat as one sees it
  int pilot_lanes = 0;    // policy vessels per world at most
  std::vector<int> first_lane;  // (entries) an entry's first pilot lane in a world
};

/// Compiles the scenario's traffic; throws InputError for what the engine cannot drive.
TrafficModel compile_traffic(const ScenarioSpec& scenario, double action_period);

/// The boat's start and its course to the goal, which encounters are placed from.
struct TrafficFrame {
  Real x, y;    // [m] start
  Real course;  // [rad] start to goal, CCW from +x
};

/// What one step's encounters give the COLREG reward term (tasks/reward.hpp).
struct ColregsStep {
  double closeness = 0;  // [-] sum over the approaching vessels
  int violations = 0;    // violation flags committed this step
};

/// Where a world's vessels go: obstacle slots from `first`, their motion states and ground
/// velocities [m/s].
struct TrafficSlots {
  LayoutSlots obstacles;  // already offset to the first traffic slot
  Real* vx;
  Real* vy;
  TrafficVessel* vessels;
};

/// Draws the vessels of `episode` of the world of RNG key `key`; each starts clear of
/// `layout` and min_start_range from the boat, or is left out after 16 draws. Stops once
/// `limit` are placed (-1: no limit), so a limit keeps the first vessels of the full draw.
/// Returns how many.
int draw_traffic(const TrafficModel& m, std::uint64_t seed, std::uint32_t key,
                 std::uint32_t episode, const TrafficFrame& frame, const ObstacleView& layout,
                 int limit, const TrafficSlots& out);

/// The boat as the traffic and the scoring see it.
colregs::Ship own_ship(Real x, Real y, Real psi, Real u, Real v);

/// Advances `count` vessels over one action period ending at episode time `time` [s]:
/// rule-following ones decide and steer against `own`, then each moves, with the current
/// (cx, cy) [m/s] where its entry drifts. Policy vessels are left to their pilot lanes.
void move_traffic(const TrafficModel& m, Real time, const colregs::Ship& own, Real cx, Real cy,
                  int count, const TrafficSlots& slots);

/// Vessel k of the slots as a colregs::Ship.
colregs::Ship vessel_ship(const TrafficSlots& slots, int k);

}  // namespace usv::detail

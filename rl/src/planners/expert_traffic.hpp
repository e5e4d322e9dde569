#pragma once
// The scripted expert among moving vessels (docs/demos.md#where-demonstrations-come-from): what its
// rollouts (expert_planner.hpp) add for each traffic vessel, predicted at its constant ground
// velocity. Inside the horizon a vessel is an obstacle that moves; past it, the closest approach
// the rollout's final course leads to is charged, which makes the expert act early (Rule 16); and
// the boat's COLREG role, latched as the scoring latches it (usv/colregs.hpp), says which side
// a give-way passes on (Rules 14, 15) and that a stand-on holds its course (Rule 17).

#include "planners/expert_planner.hpp"

#include "usv/colregs.hpp"

#include <vector>

namespace usv::rl::expert {

/// One traffic vessel as the expert sees it.
struct Vessel {
  Footprint hull;  // its box, position, heading and ground velocity now
  colregs::Encounter role = colregs::Encounter::kNone;  // the boat's, latched at detection
  double hold_heading = 0;  // [rad] the boat's heading when its role was latched
  bool detected = false;    // within the detection range: its end costs count
  bool binds = false;       // the role still constrains the course (role_binds)
  // the boat when its role was latched: the stand-on's track, as the scoring continues it
  double x0 = 0, y0 = 0, vx0 = 0, vy0 = 0;  // [m], [m/s]
  double t0 = 0;                            // [s] of the expert's clock
};

/// Whether the boat's role still constrains its course at time `t` [s]; asked again every step,
/// so a released role binds again when the geometry does. A give-way is bound while the straight
/// run to the goal at `top_speed` would pass the vessel close or on the wrong side within the
/// end cost's look-ahead (15 s: a closest approach beyond it is judged where the look-ahead ends,
/// and binds once it comes within): past that, nothing is left to give way to, and holding the
/// turn on only loses time (an overtaking of a slow vessel would hold it for most of the episode).
/// A stand-on is bound while its latched track, continued, would still pass within `stand_on_dcpa`
/// [m] of the vessel, the scoring's own test (colregs::track: Rule 17 binds while standing on leads
/// into the risk); a crossing stand-on stays barred from turning to port either way (Rule 17(c)).
bool role_binds(const Vessel& v, const Pose& boat, double goal_x, double goal_y, double top_speed,
                double t, double stand_on_dcpa);

/// What the vessels make of one rollout state at time t [s] from now.
struct VesselStep {
  bool hit = false;    // a predicted hull within the hard gap: the rollout is infeasible
  double penalty = 0;  // [m of path] closeness within the soft gap
};
VesselStep vessel_step(const std::vector<Vessel>& vessels, double x, double y, double t);

/// The boat at a rollout's end: position, heading, speed, time from now.
struct RolloutEnd {
  double x, y, psi, u, t;  // [m], [m], [rad], [m/s], [s]
};

/// [m of path] what the rollout's end leads to past the horizon: a close approach on the
/// final course, a give-way passing on the wrong side, a stand-on off its course. `x0, y0` is
/// the boat now (the stand-on's close-quarters test).
double vessel_end_cost(const std::vector<Vessel>& vessels, const RolloutEnd& end, double x0,
                       double y0);

}  // namespace usv::rl::expert

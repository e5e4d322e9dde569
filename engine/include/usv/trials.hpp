#pragma once
/// @file trials.hpp
/// Manoeuvring trials of Sec. 2.3 (emergency braking, Table 1; turning circle, Table 2), their
/// reference data, and the least-squares identification of vessel parameters from them.
/// Protocols: docs/maneuvering.md.

#include "usv/model.hpp"
#include "usv/vessel.hpp"

#include <string>
#include <vector>

namespace usv {

/// One braking trial: glide distance after the thrust is cut at `speed`.
struct BrakingReference {
  double speed = 0;      // [m/s] steady approach speed
  double actual = 0;     // [m] measured on the real boat
  double simulated = 0;  // [m] the paper's own simulator ("virtual"); 0 if unknown
};

/// Metric names of a turning trial, in table order.
inline constexpr const char* kTurningMetrics[4] = {"advance", "tactical_diameter", "transfer",
                                                   "steady_diameter"};

/// One turning ("spin") trial, identified by its steady yaw rate.
struct TurningReference {
  int scenario = 0;
  double yaw_rate = 0;       // [rad/s] steady yaw rate that defines the scenario
  double actual[4] = {};     // [m] per kTurningMetrics, real boat
  double simulated[4] = {};  // [m] the paper's simulator; 0 if unknown
};

/// Reference trial data: the paper's Tables 1 and 2 by default, or a user's CSV.
struct TrialData {
  std::string source;
  std::vector<BrakingReference> braking;
  std::vector<TurningReference> turning;
  double top_speed = 1.5;  // [m/s] straight-line speed at full push (Sec. 2.2.1, "1.5")
};

/// Tables 1 and 2 of the paper, and its stated top speed (read as m/s,
/// ../shared/reference/usv_physics.md §2.4).
TrialData paper_trial_data();

/// Reads trial data from CSV (docs/maneuvering.md#csv); throws InputError naming file and line.
TrialData load_trial_csv(const std::string& path);

/// The CSV text of `data`, readable by load_trial_csv.
std::string format_trial_csv(const TrialData& data);

/// Trial protocol constants.
struct TrialProtocol {
  double stop_speed = 0.02;  // [m/s] the boat counts as stopped below this surge speed
  double max_time = 120.0;   // [s] limit of one trial run
};

/// Push that holds surge speed u on a straight course in calm water and still air (0..1; > 1 if
/// unreachable).
double push_for_speed(const Model& model, double u);

struct BrakingResult {
  double speed = 0;          // [m/s] approach speed
  double glide = 0;          // [m] distance run from thrust cut until u < stop_speed
  double time = 0;           // [s] time until u < stop_speed
  std::vector<double> x, y;  // [m] sampled track, one point per 0.1 s
};

/// Emergency braking from a steady `speed`: push drops to 0 at t = 0, the boat glides.
BrakingResult run_braking(const Model& model, double speed, const TrialProtocol& protocol = {});

struct TurningResult {
  double approach_speed = 0;  // [m/s]
  double push = 0, turn = 0;  // commands held through the turn
  double yaw_rate = 0;        // [rad/s] steady yaw rate reached
  double speed = 0;           // [m/s] steady speed in the turn
  double metric[4] = {};      // [m] per kTurningMetrics
  std::vector<double> x, y;   // [m] sampled track, one point per 0.1 s
};

/// Steady yaw rate under (push, turn) held from a straight approach [rad/s].
double steady_yaw_rate(const Model& model, double push, double turn);

/// Turning circle from a straight, steady approach at `approach_speed` (push held), with the
/// turn command solved so that the steady yaw rate is `yaw_rate` (|turn| <= 1; the closest
/// reachable rate otherwise). Sign of yaw_rate picks the side (> 0: to port). An approach above
/// the top speed runs at full push; approach_speed in the result is the speed actually run.
TurningResult run_turning(const Model& model, double approach_speed, double yaw_rate,
                          const TrialProtocol& protocol = {});

/// Turning circle under given commands (no solving).
TurningResult run_turning_with_commands(const Model& model, double push, double turn,
                                        const TrialProtocol& protocol = {});

/// Result of calibrate_vessel.
struct CalibrationResult {
  VesselSpec vessel;                    // identified parameters
  std::vector<double> approach_speeds;  // [m/s] per turning trial (the paper does not give them)
  double cost = 0;                      // sum of squared relative errors
  int evaluations = 0;
  std::string report;  // human-readable summary of the fit
};

/// Identifies surge damping, sway/yaw damping, cross-flow drag, jet thrust and nozzle angle,
/// and the turning trials' approach speeds, by Levenberg-Marquardt on the relative errors of
/// every trial metric and the top speed. Mass, inertia and added masses stay as given.
CalibrationResult calibrate_vessel(const VesselSpec& initial, const WaterSpec& water,
                                   const TrialData& data, const TrialProtocol& protocol = {});

}  // namespace usv

#pragma once
/// @file trials.hpp
/// Manoeuvring trials of Sec. 2.3 (emergency braking, Table 1; turning circle, Table 2), their
/// reference data, and the least-squares identification of vessel parameters from them.
/// Protocols: docs/maneuvering.md.

#include "usv/model.hpp"
#include "usv/vessel.hpp"

#include <functional>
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

/// Tables 1 and 2 of the paper, and its stated top speed ("1.5 mph", read as m/s: its own trials
/// run up to about 1.2 m/s, well above 1.5 mph = 0.67 m/s;
/// docs/maneuvering.md#calibration-usv-calibrate).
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

/// Turning circle from a straight, steady approach under `push` (held), with the turn command
/// solved for the steady yaw rate as in run_turning.
TurningResult run_turning_at_push(const Model& model, double push, double yaw_rate,
                                  const TrialProtocol& protocol = {});

/// Turning circle under given commands (no solving).
TurningResult run_turning_with_commands(const Model& model, double push, double turn,
                                        const TrialProtocol& protocol = {});

/// Straight-line speed settled under `push` in calm water and still air [m/s].
double speed_for_push(const Model& model, double push);

/// Candidate laws for the braking glide (docs/maneuvering.md#mechanisms): which surge-resistance,
/// jet and trial-protocol terms the identification may use. Every law also identifies the sway,
/// yaw and jet parameters and the turning trials' push law.
enum class BrakingLaw {
  LinearQuadraticTail,  // d1, d2 and the low-speed tail u*
  LinearTail,           // d1 and u*, d2 = 0: glide affine in speed above u*
  LinearTailSpinDown,   // LinearTail plus the impeller spin-down time constant
  LinearQuadraticStop,  // d1 and d2 without a tail, the trial's stop speed identified
};
inline constexpr BrakingLaw kBrakingLaws[4] = {
    BrakingLaw::LinearQuadraticTail, BrakingLaw::LinearTail, BrakingLaw::LinearTailSpinDown,
    BrakingLaw::LinearQuadraticStop};

/// "lin-quad-tail", "linear-tail", "linear-tail-spin-down", "lin-quad-stop".
const char* braking_law_name(BrakingLaw law);
/// Inverse of braking_law_name; throws InputError listing the names.
BrakingLaw parse_braking_law(const std::string& name);

struct CalibrationOptions {
  /// The law `usv calibrate --cross-validate` selects on the paper's data (docs/maneuvering.md).
  BrakingLaw law = BrakingLaw::LinearTailSpinDown;
  bool priors = true;  // literature priors on every parameter that has one (MAP, not plain LS)
  int starts = 6;      // multi-start points, 1..6
};

/// Assumed scatter of one trial value, relative [-]: the weight that puts the priors and the
/// trial residuals on one scale (a prior residual of z standard deviations counts as a relative
/// trial error of kTrialScatter * z).
inline constexpr double kTrialScatter = 0.02;

/// One identified parameter with its prior and its uncertainty at the optimum.
struct ParameterEstimate {
  std::string name;        // vessel-file key ("push_intercept", "push_per_yaw_rate": push law)
  double value = 0;        // in the file's unit (degrees for the nozzle angle)
  bool relative = true;    // sigmas below are relative (log-normal), else absolute
  bool has_prior = false;  // a literature prior enters the cost
  double prior = 0, prior_sigma = 0;
  double data_sigma = 0;       // standard deviation from the trials alone (inf: undetermined)
  double posterior_sigma = 0;  // with the priors (= data_sigma without them)
  bool prior_dominated() const { return has_prior && data_sigma > 0.5 * prior_sigma; }
};

/// Result of calibrate_vessel.
struct CalibrationResult {
  VesselSpec vessel;  // identified parameters
  BrakingLaw law = BrakingLaw::LinearTail;
  std::vector<double> approach_speeds;  // [m/s] per turning trial, from the push law
  double push_intercept = 0;            // [-] turning trials' approach push = a + b |r|
  double push_per_yaw_rate = 0;         // [s/rad] b
  double cost = 0;                      // sum of squared relative errors of the trial values
  double prior_cost = 0;                // sum of the prior rows' squares
  int evaluations = 0;
  std::vector<ParameterEstimate> parameters;
  double condition_data = 0;       // condition number of the Gauss-Newton Hessian, trials only
  double condition_posterior = 0;  // with the priors
  int num_residuals = 0;           // trial values fitted
  std::string report;              // human-readable summary of the fit
};

/// Approach push of a turning trial with steady yaw rate `yaw_rate` under the fitted push law,
/// clipped to [0, 1].
double turning_push(const CalibrationResult& result, double yaw_rate);

/// Identifies the surge law's terms (per options.law), sway/yaw damping, cross-flow drag, jet
/// thrust, nozzle angle and differential gain, and the turning trials' push law, by
/// Levenberg-Marquardt on the relative errors of every trial value and the top speed, plus the
/// priors' rows; then the parameter uncertainty at the optimum. Mass, inertia and added masses
/// stay as given.
CalibrationResult calibrate_vessel(const VesselSpec& initial, const WaterSpec& water,
                                   const TrialData& data, const CalibrationOptions& options = {},
                                   const TrialProtocol& protocol = {});

/// One held-out trial value predicted by the fold that left it out.
struct HeldOutPrediction {
  std::string kind;    // "braking" or "turning"
  double speed = 0;    // [m/s] braking
  int scenario = 0;    // turning
  std::string metric;  // "glide" or a kTurningMetrics name
  double actual = 0;
  double predicted = 0;  // [m] NaN if the circle did not close
  double in_sample = 0;  // [m] the same value from the fit on every trial
  double error() const;  // signed relative error of `predicted` (1 if NaN)
  double in_sample_error() const;
};

/// One fold: the identification without one trial (a braking speed or a turning scenario).
struct CrossValidationFold {
  std::string held_out;
  CalibrationResult fit;
};

struct CrossValidationResult {
  BrakingLaw law = BrakingLaw::LinearTail;
  CalibrationResult full;  // on every trial
  std::vector<CrossValidationFold> folds;
  std::vector<HeldOutPrediction> predictions;
  double braking_max = 0, braking_mean = 0;  // |held-out relative error|
  double turning_max = 0, turning_mean = 0;
};

/// Leave-one-trial-out identification: one fold per braking speed and per turning scenario
/// (the top speed is always kept). `progress` (may be empty) is called after each fit.
CrossValidationResult cross_validate(const VesselSpec& initial, const WaterSpec& water,
                                     const TrialData& data, const CalibrationOptions& options = {},
                                     const TrialProtocol& protocol = {},
                                     const std::function<void(int done, int total)>& progress = {});

}  // namespace usv

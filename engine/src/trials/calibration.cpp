// Identification of the vessel's damping and actuator parameters from the trials by
// Levenberg-Marquardt (Eigen's MINPACK port) on relative errors (docs/maneuvering.md).
#include "usv/trials.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <unsupported/Eigen/NonLinearOptimization>

namespace usv {
namespace {

constexpr double kDegree = kPi / 180.0;

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }
double logit(double p) { return std::log(p / (1.0 - p)); }

// Parameters live in an unconstrained space: each physical value is lo + (hi - lo) *
// logistic(p) inside a generous physical range, so no step of the solver leaves it.
struct Range {
  double lo, hi;
  double decode(double p) const { return lo + (hi - lo) * logistic(p); }
  double encode(double value) const {
    const double f = std::clamp((value - lo) / (hi - lo), 1e-6, 1.0 - 1e-6);
    return logit(f);
  }
};

struct Parameterisation {
  static constexpr int kVessel = 11;
  // Physically plausible ranges for a 1 m, 15 kg monohull. Wider ranges fit the trials a little
  // better with unphysical values (C_D = 5, 60 degree nozzles): the ranges are part of the model.
  static constexpr Range kRanges[kVessel] = {
      {0.5, 20.0},                      // surge_linear [N s/m]
      {0.0, 10.0},                      // surge_quadratic [N s^2/m^2]
      {0.02, 0.5},                      // surge_tail_speed [m/s]
      {5.0, 300.0},                     // sway_linear Y_v [N s/m]
      {-30.0, 30.0},                    // sway_yaw Y_r [N s]
      {-30.0, 30.0},                    // yaw_sway N_v [N s]
      {0.05, 10.0},                     // yaw_linear N_r [N m s]
      {0.3, 2.0},                       // crossflow_drag [-], Hoerner's range for flat sections
      {0.5, 50.0},                      // max_thrust [N]
      {5.0 * kDegree, 35.0 * kDegree},  // max_nozzle_angle [rad]: jet nozzles deflect <= ~30 deg
      {0.0, 1.0},                       // differential_gain [-]
  };
  static constexpr Range kSpeed = {0.2, 3.0};  // approach speed [m/s]
  int num_turning = 0;

  int size() const { return kVessel + num_turning; }

  static std::array<double*, kVessel> fields(VesselSpec& v) {
    DampingSpec& d = v.damping;
    return {&d.surge_linear,
            &d.surge_quadratic,
            &d.surge_tail_speed,
            &d.sway_linear,
            &d.sway_yaw,
            &d.yaw_sway,
            &d.yaw_linear,
            &d.crossflow_drag,
            &v.jets.max_thrust,
            &v.jets.max_nozzle_angle,
            &v.jets.differential_gain};
  }

  Eigen::VectorXd encode(VesselSpec v, const std::vector<double>& speeds) const {
    Eigen::VectorXd p(size());
    const auto f = fields(v);
    for (int i = 0; i < kVessel; ++i) p[i] = kRanges[i].encode(*f[i]);
    for (int t = 0; t < num_turning; ++t) p[kVessel + t] = kSpeed.encode(speeds[t]);
    return p;
  }

  VesselSpec decode(const Eigen::VectorXd& p, VesselSpec v, std::vector<double>& speeds) const {
    const auto f = fields(v);
    for (int i = 0; i < kVessel; ++i) *f[i] = kRanges[i].decode(p[i]);
    speeds.assign(num_turning, 0.0);
    for (int t = 0; t < num_turning; ++t) speeds[t] = kSpeed.decode(p[kVessel + t]);
    return v;
  }
};

struct TrialResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const VesselSpec& initial;
  const WaterSpec& water;
  const TrialData& data;
  const TrialProtocol& protocol;
  Parameterisation parameterisation;
  mutable int evaluations = 0;

  int inputs() const { return parameterisation.size(); }
  int values() const { return static_cast<int>(data.braking.size() + 5 * data.turning.size()) + 1; }

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& residual) const {
    ++evaluations;
    std::vector<double> speeds;
    const VesselSpec vessel = parameterisation.decode(p, initial, speeds);
    const Model model = compile_model(vessel, water);
    int row = 0;
    for (const BrakingReference& b : data.braking) {
      residual[row++] = run_braking(model, b.speed, protocol).glide / b.actual - 1.0;
    }
    for (std::size_t t = 0; t < data.turning.size(); ++t) {
      const TurningReference& ref = data.turning[t];
      const TurningResult r = run_turning(model, speeds[t], ref.yaw_rate, protocol);
      for (int m = 0; m < 4; ++m) {
        // an unfinished circle counts as a 100 % miss, keeping the cost finite
        residual[row++] = std::isfinite(r.metric[m]) ? r.metric[m] / ref.actual[m] - 1.0 : 1.0;
      }
      residual[row++] = r.yaw_rate / ref.yaw_rate - 1.0;
    }
    residual[row++] = model.top_speed / data.top_speed - 1.0;
    return 0;
  }

  // Forward differences with a fixed step in the unconstrained space: relative steps of
  // ~0.2 % stay well above the trials' float and root-solve noise (~1e-6).
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& jacobian) const {
    constexpr double kStep = 2e-3;
    Eigen::VectorXd base(values()), shifted(values());
    (*this)(p, base);
    for (int j = 0; j < inputs(); ++j) {
      Eigen::VectorXd q = p;
      q[j] += kStep;
      (*this)(q, shifted);
      jacobian.col(j) = (shifted - base) / kStep;
    }
    return 0;
  }
};

// Starting points of the multi-start search: the residuals have several local minima (e.g. one
// where the tightest turn saturates the nozzle), so LM starts from the caller's values and from
// spreads of the sway/yaw coupling and nozzle authority around them.
std::vector<VesselSpec> starting_points(const VesselSpec& initial) {
  std::vector<VesselSpec> starts;
  for (const double sway : {1.0, 2.0}) {
    for (const double nozzle : {1.0, 0.6, 1.6}) {
      VesselSpec v = initial;
      v.damping.sway_linear *= sway;
      v.damping.yaw_sway *= sway;
      v.jets.max_nozzle_angle = std::min(v.jets.max_nozzle_angle * nozzle, 30.0 * kDegree);
      starts.push_back(v);
    }
  }
  return starts;
}

}  // namespace

CalibrationResult calibrate_vessel(const VesselSpec& initial, const WaterSpec& water,
                                   const TrialData& data, const TrialProtocol& protocol) {
  std::vector<double> speeds = initial.trial_approach_speeds;
  // Without a prior, start each turn from the steady speed its diameter and yaw rate imply.
  for (std::size_t t = speeds.size(); t < data.turning.size(); ++t) {
    speeds.push_back(0.5 * data.turning[t].yaw_rate * data.turning[t].actual[3]);
  }
  const std::vector<VesselSpec> starts = starting_points(initial);
  const int num_starts = static_cast<int>(starts.size());
  std::vector<Eigen::VectorXd> solutions(num_starts);
  std::vector<double> costs(num_starts);
  std::vector<int> evaluations(num_starts);
  // Independent fits; the winner is the lowest cost, ties to the earlier start, so the result
  // does not depend on the thread count.
#pragma omp parallel for schedule(dynamic)
  for (int s = 0; s < num_starts; ++s) {
    TrialResiduals residuals{starts[s], water, data, protocol, {}, 0};
    residuals.parameterisation.num_turning = static_cast<int>(data.turning.size());
    Eigen::VectorXd p = residuals.parameterisation.encode(starts[s], speeds);
    Eigen::LevenbergMarquardt<TrialResiduals> solver(residuals);
    solver.parameters.maxfev = 400;
    solver.parameters.xtol = 1e-6;
    solver.parameters.ftol = 1e-8;
    solver.minimize(p);
    Eigen::VectorXd residual(residuals.values());
    residuals(p, residual);
    solutions[s] = p;
    costs[s] = residual.squaredNorm();
    evaluations[s] = residuals.evaluations;
  }
  const int best = static_cast<int>(std::min_element(costs.begin(), costs.end()) - costs.begin());

  TrialResiduals residuals{initial, water, data, protocol, {}, 0};
  residuals.parameterisation.num_turning = static_cast<int>(data.turning.size());
  CalibrationResult result;
  result.vessel =
      residuals.parameterisation.decode(solutions[best], initial, result.approach_speeds);
  // A requested approach above the top speed runs at full push, i.e. at the top speed: store
  // the speed the trial actually uses.
  const double fastest = compile_model(result.vessel, water).top_speed;
  for (double& speed : result.approach_speeds) speed = std::min(speed, fastest);
  result.vessel.trial_approach_speeds = result.approach_speeds;
  Eigen::VectorXd final_residual(residuals.values());
  residuals(solutions[best], final_residual);
  result.cost = costs[best];
  for (const int e : evaluations) result.evaluations += e;
  std::ostringstream report;
  report << std::setprecision(4) << "Levenberg-Marquardt from " << num_starts
         << " starting points: " << result.evaluations << " trial evaluations; best start " << best
         << ", sum of squared relative errors " << result.cost << ", largest |relative error| "
         << final_residual.cwiseAbs().maxCoeff();
  result.report = report.str();
  return result;
}

}  // namespace usv

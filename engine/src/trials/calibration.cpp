// Identification of the vessel's damping and actuator parameters from the trials by
// Levenberg-Marquardt (Eigen's MINPACK port) on relative errors and prior rows
// (docs/maneuvering.md#calibration).
#include "trials/calibration_problem.hpp"

#include "usv/trials.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <unsupported/Eigen/NonLinearOptimization>

namespace usv {
namespace {

struct TrialResiduals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const detail::CalibrationProblem& problem;
  mutable int evaluations = 0;

  int inputs() const { return problem.size(); }
  int values() const { return problem.num_residuals(); }

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& residual) const {
    ++evaluations;
    problem.residuals(problem.decode(p), residual);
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
std::vector<VesselSpec> starting_points(const VesselSpec& initial, int count) {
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
  starts.resize(std::clamp(count, 1, static_cast<int>(starts.size())));
  return starts;
}

}  // namespace

double turning_push(const CalibrationResult& result, double yaw_rate) {
  return std::clamp(result.push_intercept + result.push_per_yaw_rate * std::fabs(yaw_rate), 0.0,
                    1.0);
}

CalibrationResult calibrate_vessel(const VesselSpec& initial, const WaterSpec& water,
                                   const TrialData& data, const CalibrationOptions& options,
                                   const TrialProtocol& protocol) {
  const detail::CalibrationProblem problem(initial, water, data, options, protocol);
  const std::vector<VesselSpec> starts = starting_points(initial, options.starts);
  const int num_starts = static_cast<int>(starts.size());
  std::vector<Eigen::VectorXd> solutions(num_starts);
  std::vector<double> costs(num_starts);
  std::vector<int> evaluations(num_starts);
  // Independent fits; the winner is the lowest cost, ties to the earlier start, so the result
  // does not depend on the thread count.
#pragma omp parallel for schedule(dynamic)
  for (int s = 0; s < num_starts; ++s) {
    TrialResiduals residuals{problem, 0};
    Eigen::VectorXd p = problem.encode(problem.values_of(starts[s]));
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
  const Eigen::VectorXd theta = problem.decode(solutions[best]);

  CalibrationResult result;
  result.law = options.law;
  result.vessel = problem.vessel(theta);
  for (int i = 0; i < problem.size(); ++i) {
    const int k = problem.parameters()[i].push_law;
    if (k == 0) result.push_intercept = theta[i];
    if (k == 1) result.push_per_yaw_rate = theta[i];
  }
  // The approach speed each turning trial runs at (the vessel file stores speeds, so that
  // `usv maneuver turning` reruns the same trials).
  const Model model = compile_model(result.vessel, water);
  for (const TurningReference& ref : data.turning) {
    result.approach_speeds.push_back(speed_for_push(model, turning_push(result, ref.yaw_rate)));
  }
  result.vessel.trial_approach_speeds = result.approach_speeds;
  Eigen::VectorXd residual(problem.num_residuals());
  problem.residuals(theta, residual);
  result.num_residuals = problem.num_trial_residuals();
  result.cost = residual.head(problem.num_trial_residuals()).squaredNorm();
  result.prior_cost = residual.tail(problem.num_prior_residuals()).squaredNorm();
  for (const int e : evaluations) result.evaluations += e;
  detail::estimate_uncertainty(problem, theta, result);
  result.evaluations += problem.size() + 1;
  std::ostringstream report;
  report << std::setprecision(4) << "law " << braking_law_name(options.law)
         << ": Levenberg-Marquardt from " << num_starts << " starting points, "
         << result.evaluations << " trial evaluations; best start " << best
         << ", sum of squared relative errors " << result.cost << " (priors " << result.prior_cost
         << "), largest |relative error| "
         << residual.head(problem.num_trial_residuals()).cwiseAbs().maxCoeff();
  result.report = report.str();
  return result;
}

}  // namespace usv

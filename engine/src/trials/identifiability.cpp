// Identifiability at the optimum: the Gauss-Newton Hessian J^T J / sigma^2 of the trial rows,
// with and without the priors' diagonal, in log coordinates for positive parameters
// (docs/maneuvering.md#identifiability).
#include "trials/calibration_problem.hpp"

#include <cmath>
#include <limits>

namespace usv::detail {
namespace {

// Variances diag(H^+) from an eigen-decomposition; directions with an eigenvalue below 1e-12 of
// the largest count as undetermined (infinite variance in every parameter they touch).
Eigen::VectorXd variances(const Eigen::MatrixXd& hessian, double& condition) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(hessian);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();
  const double largest = lambda.maxCoeff();
  const double smallest = std::max(lambda.minCoeff(), 0.0);
  condition = smallest > 0 ? largest / smallest : std::numeric_limits<double>::infinity();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(hessian.rows());
  for (int k = 0; k < lambda.size(); ++k) {
    const Eigen::VectorXd v = eigen.eigenvectors().col(k);
    if (lambda[k] <= 1e-12 * largest) {
      for (int j = 0; j < v.size(); ++j) {
        if (std::fabs(v[j]) > 1e-6) out[j] = std::numeric_limits<double>::infinity();
      }
      continue;
    }
    out += v.cwiseProduct(v) / lambda[k];
  }
  return out;
}

}  // namespace

void estimate_uncertainty(const CalibrationProblem& problem, const Eigen::VectorXd& theta,
                          CalibrationResult& result) {
  const int n = problem.size();
  const int rows = problem.num_trial_residuals();
  const auto& parameters = problem.parameters();
  // Forward differences in q = ln(theta) (relative) or theta (absolute), 0.2 % of the scale.
  constexpr double kStep = 2e-3;
  Eigen::VectorXd base(problem.num_residuals()), shifted(problem.num_residuals());
  problem.residuals(theta, base);
  Eigen::MatrixXd jacobian(rows, n);
  for (int j = 0; j < n; ++j) {
    const FreeParameter& f = parameters[j];
    Eigen::VectorXd t = theta;
    const double h = f.relative ? kStep : kStep * f.scale();
    t[j] = f.relative ? theta[j] * std::exp(h) : theta[j] + h;
    problem.residuals(t, shifted);
    jacobian.col(j) = (shifted.head(rows) - base.head(rows)) / h;
  }
  // Conditioned in z = q / scale, so a parameter's unit does not set the condition number.
  Eigen::VectorXd scale(n);
  for (int j = 0; j < n; ++j) scale[j] = parameters[j].scale();
  const Eigen::MatrixXd jz = jacobian * scale.asDiagonal();
  const double sigma2 = kTrialScatter * kTrialScatter;
  Eigen::MatrixXd data_hessian = jz.transpose() * jz / sigma2;
  Eigen::MatrixXd posterior = data_hessian;
  const bool priors = problem.num_prior_residuals() > 0;
  for (int j = 0; j < n; ++j) {
    if (priors && parameters[j].has_prior) posterior(j, j) += 1.0;  // unit variance in z
  }
  const Eigen::VectorXd data_var = variances(data_hessian, result.condition_data);
  const Eigen::VectorXd post_var = variances(posterior, result.condition_posterior);
  result.parameters.clear();
  for (int j = 0; j < n; ++j) {
    const FreeParameter& f = parameters[j];
    ParameterEstimate e;
    e.name = f.name;
    e.relative = f.relative;
    e.has_prior = priors && f.has_prior;
    const double unit = f.relative ? 1.0 : f.to_file;  // relative sigmas carry no unit
    e.value = theta[j] * f.to_file;
    e.prior = f.prior * f.to_file;
    e.prior_sigma = f.prior_sigma * unit;
    e.data_sigma = std::sqrt(data_var[j]) * scale[j] * unit;
    e.posterior_sigma = std::sqrt(post_var[j]) * scale[j] * unit;
    result.parameters.push_back(e);
  }
}

}  // namespace usv::detail

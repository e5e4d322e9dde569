#pragma once
/// @file gaussian.hpp
/// Diagonal Gaussian policy head: log-probabilities, entropy and their gradients with respect to
/// the mean and the (state-independent) log standard deviation.

#include <Eigen/Dense>

#include <cmath>

namespace usv::rl {

inline constexpr double kLogTwoPi = 1.8378770664093454836;

/// log N(action | mean, diag(exp(log_std))^2) per sample; columns are samples.
template <class Matrix, class Vector>
Eigen::Matrix<typename Matrix::Scalar, 1, Eigen::Dynamic> gaussian_log_prob(const Matrix& action,
                                                                            const Matrix& mean,
                                                                            const Vector& log_std) {
  using Scalar = typename Matrix::Scalar;
  const Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, 1> inverse_std =
      (-log_std.array()).exp().matrix();
  const Matrix z = (action - mean).array().colwise() * inverse_std.array();
  const Scalar constant = -log_std.sum() - Scalar(0.5) * static_cast<Scalar>(kLogTwoPi) *
                                               static_cast<Scalar>(mean.rows());
  return (-Scalar(0.5) * z.array().square().colwise().sum() + constant).matrix();
}

/// Entropy of the diagonal Gaussian: sum over dimensions of 0.5 + 0.5 log(2 pi) + log_std.
template <class Vector>
typename Vector::Scalar gaussian_entropy(const Vector& log_std) {
  using Scalar = typename Vector::Scalar;
  return (log_std.array() + Scalar(0.5) + Scalar(0.5) * static_cast<Scalar>(kLogTwoPi)).sum();
}

/// d log_prob / d mean per sample: (action - mean) / std^2.
template <class Matrix, class Vector>
Matrix gaussian_log_prob_grad_mean(const Matrix& action, const Matrix& mean,
                                   const Vector& log_std) {
  const Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, 1> inverse_var =
      (-2 * log_std.array()).exp().matrix();
  return (action - mean).array().colwise() * inverse_var.array();
}

/// d log_prob / d log_std per sample: ((action - mean) / std)^2 - 1.
template <class Matrix, class Vector>
Matrix gaussian_log_prob_grad_log_std(const Matrix& action, const Matrix& mean,
                                      const Vector& log_std) {
  using Scalar = typename Matrix::Scalar;
  const Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, 1> inverse_std =
      (-log_std.array()).exp().matrix();
  const Matrix z = (action - mean).array().colwise() * inverse_std.array();
  return (z.array().square() - Scalar(1)).matrix();
}

}  // namespace usv::rl

#pragma once
/// @file adam.hpp
/// Adam (Kingma & Ba 2015) over a flat parameter vector, with optional global gradient-norm
/// clipping (the modern PPO profile: Huang et al. 2022, "The 37 implementation details of PPO",
/// core detail 11; docs/learner.md#sources).

#include "usv/assert.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace usv::rl {

struct AdamSpec {
  double learning_rate = 3e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;       // PyTorch's default; CleanRL uses 1e-5
  double max_grad_norm = 0.0;  // 0: no clipping
};

template <class Scalar>
class Adam {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  Adam(Eigen::Index size, AdamSpec spec)
      : spec_(spec), m_(Vector::Zero(size)), v_(Vector::Zero(size)) {}

  /// One update of `parameters` from `gradients` (which clipping may rescale in place).
  /// Returns the gradient norm before clipping.
  double step(Vector& parameters, Vector& gradients) {
    USV_ASSERT(parameters.size() == m_.size() && gradients.size() == m_.size(),
               "Adam::step: parameter or gradient size differs from the optimiser's");
    const double norm = gradients.template cast<double>().norm();
    if (spec_.max_grad_norm > 0 && norm > spec_.max_grad_norm) {
      gradients *= static_cast<Scalar>(spec_.max_grad_norm / (norm + 1e-12));
    }
    ++t_;
    const Scalar b1 = static_cast<Scalar>(spec_.beta1), b2 = static_cast<Scalar>(spec_.beta2);
    m_ = b1 * m_ + (Scalar(1) - b1) * gradients;
    v_ = b2 * v_ + (Scalar(1) - b2) * gradients.cwiseAbs2();
    // bias corrections folded into the step size (Kingma & Ba, Sec. 2)
    const double correction1 = 1.0 - std::pow(spec_.beta1, t_);
    const double correction2 = 1.0 - std::pow(spec_.beta2, t_);
    const Scalar rate =
        static_cast<Scalar>(spec_.learning_rate * std::sqrt(correction2) / correction1);
    const Scalar eps = static_cast<Scalar>(spec_.epsilon * std::sqrt(correction2));
    parameters.array() -= rate * m_.array() / (v_.array().sqrt() + eps);
    return norm;
  }

  long long steps() const { return t_; }
  const Vector& first_moment() const { return m_; }
  const Vector& second_moment() const { return v_; }
  Vector& first_moment() { return m_; }
  Vector& second_moment() { return v_; }
  void set_steps(long long t) { t_ = t; }
  AdamSpec& spec() { return spec_; }

 private:
  AdamSpec spec_;
  Vector m_, v_;
  long long t_ = 0;
};

}  // namespace usv::rl

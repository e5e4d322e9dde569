#pragma once
/// @file mlp.hpp
/// Batched multilayer perceptrons on Eigen: ReLU hidden layers, a linear or tanh output, forward
/// and backward over a batch stored one sample per column. Parameters and gradients live in one
/// flat vector each, viewed per layer through Eigen::Map, so an optimiser updates all of them in
/// one vectorised pass.

#include "usv/assert.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::rl {

enum class OutputActivation { kLinear, kTanh };

/// Layer sizes, input first: {94, 512, 256, 2} is the paper's actor (Sec. 3.5, 4.4.1).
struct MlpSpec {
  std::vector<int> sizes;
  OutputActivation output = OutputActivation::kLinear;
};

/// Number of parameters of `spec`: sum over layers of out x in weights plus out biases.
inline std::int64_t parameter_count(const MlpSpec& spec) {
  std::int64_t n = 0;
  for (std::size_t i = 1; i < spec.sizes.size(); ++i) {
    n += static_cast<std::int64_t>(spec.sizes[i]) * spec.sizes[i - 1] + spec.sizes[i];
  }
  return n;
}

template <class Scalar>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<Matrix>;
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  using VectorMap = Eigen::Map<Vector>;
  using ConstVectorMap = Eigen::Map<const Vector>;

  explicit Mlp(MlpSpec spec) : spec_(std::move(spec)) {
    if (spec_.sizes.size() < 2) throw std::invalid_argument("Mlp: needs at least two sizes");
    std::int64_t offset = 0;
    for (std::size_t i = 1; i < spec_.sizes.size(); ++i) {
      weight_offset_.push_back(offset);
      offset += static_cast<std::int64_t>(spec_.sizes[i]) * spec_.sizes[i - 1];
      bias_offset_.push_back(offset);
      offset += spec_.sizes[i];
    }
    parameters_ = Vector::Zero(offset);
    gradients_ = Vector::Zero(offset);
    pre_.resize(layers());
    post_.resize(layers());
    delta_.resize(layers());
  }

  int layers() const { return static_cast<int>(spec_.sizes.size()) - 1; }
  int inputs() const { return spec_.sizes.front(); }
  int outputs() const { return spec_.sizes.back(); }
  const MlpSpec& spec() const { return spec_; }

  Vector& parameters() { return parameters_; }
  const Vector& parameters() const { return parameters_; }
  Vector& gradients() { return gradients_; }
  const Vector& gradients() const { return gradients_; }

  MatrixMap weight(int layer) {
    return MatrixMap(parameters_.data() + weight_offset_[layer], spec_.sizes[layer + 1],
                     spec_.sizes[layer]);
  }
  ConstMatrixMap weight(int layer) const {
    return ConstMatrixMap(parameters_.data() + weight_offset_[layer], spec_.sizes[layer + 1],
                          spec_.sizes[layer]);
  }
  VectorMap bias(int layer) {
    return VectorMap(parameters_.data() + bias_offset_[layer], spec_.sizes[layer + 1]);
  }
  ConstVectorMap bias(int layer) const {
    return ConstVectorMap(parameters_.data() + bias_offset_[layer], spec_.sizes[layer + 1]);
  }

  /// Forward pass over `input` [inputs x batch]; keeps the activations for backward(). `input`
  /// must stay alive and unchanged until then (it is referenced, not copied).
  const Matrix& forward(Matrix&& input) = delete;  // a temporary would dangle in backward()
  const Matrix& forward(const Matrix& input) {
    USV_ASSERT(input.rows() == spec_.sizes.front(), "Mlp::forward: input rows != input size");
    USV_ASSERT(input.allFinite(), "Mlp::forward: non-finite input");
    input_ = &input;
    const Matrix* previous = input_;
    for (int l = 0; l < layers(); ++l) {
      pre_[l].noalias() = weight(l) * *previous;
      pre_[l].colwise() += bias(l);
      if (l + 1 < layers()) {
        post_[l] = pre_[l].cwiseMax(Scalar(0));
      } else if (spec_.output == OutputActivation::kTanh) {
        post_[l] = pre_[l].array().tanh();
      } else {
        post_[l] = pre_[l];
      }
      previous = &post_[l];
    }
    return post_.back();
  }

  /// The forward pass for inference: the same operations as forward() into caller-owned buffers
  /// (`output` [outputs x batch], `scratch` two hidden-layer buffers), keeping nothing, so copies
  /// of the buffers let several threads run one network at once (batched_forward.hpp).
  template <class Input>
  void infer(const Input& input, Matrix& output, Matrix (&scratch)[2]) const {
    USV_ASSERT(input.rows() == spec_.sizes.front(), "Mlp::infer: input rows != input size");
    for (int l = 0; l < layers(); ++l) {
      Matrix& pre = l + 1 < layers() ? scratch[l % 2] : output;
      if (l == 0) {
        pre.noalias() = weight(l) * input;
      } else {
        pre.noalias() = weight(l) * scratch[(l - 1) % 2];
      }
      pre.colwise() += bias(l);
      if (l + 1 < layers()) {
        pre = pre.cwiseMax(Scalar(0));
      } else if (spec_.output == OutputActivation::kTanh) {
        pre = pre.array().tanh();
      }
    }
  }

  /// The last forward() output [outputs x batch].
  const Matrix& output() const { return post_.back(); }

  /// Accumulates into gradients() the gradient of a loss whose derivative with respect to the
  /// last forward() output is `output_gradient` [outputs x batch]; returns nothing about the input.
  void backward(const Matrix& output_gradient) {
    USV_ASSERT(input_ != nullptr, "Mlp::backward before forward");
    USV_ASSERT(
        output_gradient.rows() == spec_.sizes.back() && output_gradient.cols() == input_->cols(),
        "Mlp::backward: gradient shape differs from the last forward output");
    // one buffer per layer, so no step reallocates once the batch size is fixed
    Matrix& top = delta_[layers() - 1];
    top = output_gradient;
    if (spec_.output == OutputActivation::kTanh) {
      top.array() *= Scalar(1) - post_.back().array().square();
    }
    for (int l = layers() - 1; l >= 0; --l) {
      const Matrix& below = l == 0 ? *input_ : post_[l - 1];
      const Matrix& delta = delta_[l];
      MatrixMap(gradients_.data() + weight_offset_[l], spec_.sizes[l + 1], spec_.sizes[l])
          .noalias() += delta * below.transpose();
      VectorMap(gradients_.data() + bias_offset_[l], spec_.sizes[l + 1]) += delta.rowwise().sum();
      if (l > 0) {
        // ReLU: the gradient passes where the unit was active
        Matrix& next = delta_[l - 1];
        next.noalias() = weight(l).transpose() * delta;
        next = (pre_[l - 1].array() > Scalar(0)).select(next, Scalar(0));
      }
    }
  }

  /// The gradient with respect to the last forward() input [inputs x batch] of a loss whose
  /// derivative with respect to that forward's output is `output_gradient`; gradients() is left
  /// untouched (SAC's actor loss differentiates the critics with respect to the action only).
  void backward_to_input(const Matrix& output_gradient, Matrix& input_gradient) {
    USV_ASSERT(input_ != nullptr, "Mlp::backward_to_input before forward");
    USV_ASSERT(
        output_gradient.rows() == spec_.sizes.back() && output_gradient.cols() == input_->cols(),
        "Mlp::backward_to_input: gradient shape differs from the last forward output");
    Matrix& top = delta_[layers() - 1];
    top = output_gradient;
    if (spec_.output == OutputActivation::kTanh) {
      top.array() *= Scalar(1) - post_.back().array().square();
    }
    for (int l = layers() - 1; l > 0; --l) {
      Matrix& next = delta_[l - 1];
      next.noalias() = weight(l).transpose() * delta_[l];
      next = (pre_[l - 1].array() > Scalar(0)).select(next, Scalar(0));
    }
    input_gradient.noalias() = weight(0).transpose() * delta_[0];
  }

  void zero_gradients() { gradients_.setZero(); }

  /// He-uniform weights for ReLU layers (fan-in), zero biases; `uniform()` returns U[0, 1).
  template <class Uniform>
  void initialise(Uniform&& uniform, Scalar output_scale = Scalar(1)) {
    for (int l = 0; l < layers(); ++l) {
      const Scalar bound =
          std::sqrt(Scalar(6) / spec_.sizes[l]) * (l + 1 == layers() ? output_scale : Scalar(1));
      MatrixMap w = weight(l);
      for (Eigen::Index i = 0; i < w.size(); ++i) {
        w.data()[i] = bound * (Scalar(2) * static_cast<Scalar>(uniform()) - Scalar(1));
      }
      bias(l).setZero();
    }
  }

 private:
  MlpSpec spec_;
  std::vector<std::int64_t> weight_offset_, bias_offset_;
  Vector parameters_, gradients_;
  const Matrix* input_ = nullptr;
  std::vector<Matrix> pre_, post_, delta_;  // per layer: W a + b, its activation, dL/d(W a + b)
};

}  // namespace usv::rl

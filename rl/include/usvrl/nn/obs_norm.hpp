#pragma once
/// @file obs_norm.hpp
/// Running observation normalisation (the modern profile; Huang et al. 2022, continuous-action
/// details 6-7, CleanRL's NormalizeObservation):
/// o' = clip((o - mean) / sqrt(var + eps), -clip, clip), with mean and variance over every
/// observation collected so far (Chan et al.'s parallel merge of batches). Disabled, it is the
/// identity and touches nothing, so the paper profile stays bitwise as is.

#include "usv/assert.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace usv::rl {

struct ObservationNormalizer {
  bool enabled = false;
  Eigen::VectorXd mean;      // (obs_dim)
  Eigen::VectorXd variance;  // (obs_dim) population variance
  double count = 0;          // observations merged so far
  float epsilon = 1e-8f;
  float clip = 10.0f;

  void reset(int obs_dim, bool on) {
    enabled = on;
    mean = Eigen::VectorXd::Zero(obs_dim);
    variance = Eigen::VectorXd::Ones(obs_dim);
    count = 0;
  }

  /// Mean and population variance of one batch of raw observations, what merge() adds.
  struct Moments {
    Eigen::VectorXd mean, variance;  // (obs_dim)
    double count = 0;
  };
  static Moments moments(const Eigen::MatrixXf& raw) {
    Moments m;
    m.count = static_cast<double>(raw.cols());
    const Eigen::MatrixXd batch = raw.cast<double>();
    m.mean = batch.rowwise().mean();
    m.variance = (batch.colwise() - m.mean).array().square().rowwise().sum() / m.count;
    return m;
  }

  /// Merges a batch's moments into the statistics; shards' batches merged one after another in a
  /// fixed order give the same statistics on every rank (docs/distributed.md).
  void merge(const Moments& b) {
    if (!enabled || b.count == 0) return;
    const double n = b.count;
    const double total = count + n;
    const Eigen::VectorXd delta = b.mean - mean;
    const Eigen::VectorXd m2 =
        variance * count + b.variance * n + delta.array().square().matrix() * (count * n / total);
    mean += delta * (n / total);
    variance = m2 / total;
    count = total;
  }

  /// Merges a batch [obs_dim x n] of raw observations into the statistics.
  void update(const Eigen::MatrixXf& raw) {
    if (!enabled || raw.cols() == 0) return;
    USV_ASSERT(raw.rows() == mean.size(), "ObservationNormalizer::update: rows != obs_dim");
    USV_ASSERT(raw.allFinite(), "ObservationNormalizer::update: non-finite observation");
    merge(moments(raw));
  }

  /// Normalises `obs` [obs_dim x n] in place with the current statistics.
  void apply(Eigen::MatrixXf& obs) const {
    if (!enabled) return;
    USV_ASSERT(obs.rows() == mean.size(), "ObservationNormalizer::apply: rows != obs_dim");
    const Eigen::VectorXf m = mean.cast<float>();
    const Eigen::VectorXf inv = (variance.cast<float>().array() + epsilon).rsqrt().matrix();
    for (Eigen::Index j = 0; j < obs.cols(); ++j) {
      obs.col(j) = ((obs.col(j) - m).cwiseProduct(inv)).cwiseMax(-clip).cwiseMin(clip);
    }
  }
};

}  // namespace usv::rl

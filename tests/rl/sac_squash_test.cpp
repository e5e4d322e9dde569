// Tests rl/src/sac/sac_squash.cpp: the tanh-squashed Gaussian's log-probability is the density of
// the env action (change of variables, and it integrates to one), and its gradient matches
// finite differences.
#include "usvrl/sac/sac.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl {
namespace {

// A 2 x n head of means and raw log-stds and its noise, fixed values in a useful range.
Matrix test_head(int n) {
  Matrix head(4, n);
  for (int b = 0; b < n; ++b) {
    head(0, b) = 0.3f * std::sin(1.3f * b);
    head(1, b) = -0.8f + 0.2f * b;
    head(2, b) = -0.4f + 0.1f * b;
    head(3, b) = 0.2f * std::cos(0.7f * b);
  }
  return head;
}

Matrix test_noise(int n) {
  Matrix noise(2, n);
  for (int b = 0; b < n; ++b) {
    noise(0, b) = 1.1f * std::cos(2.1f * b);
    noise(1, b) = -0.9f + 0.35f * b;
  }
  return noise;
}

TEST(SquashedGaussian, LogProbIsTheChangeOfVariablesOfTheGaussian) {
  const SacSpec spec;
  const Matrix head = test_head(6), noise = test_noise(6);
  SquashedSample s;
  squashed_gaussian_sample(spec, head, noise, s);
  for (int b = 0; b < 6; ++b) {
    double expected = 0;
    for (int k = 0; k < 2; ++k) {
      // in double, from the definitions: u ~ N(mean, std), env = scale tanh(u) + offset
      const double log_std = spec.log_std_min + 0.5 * (spec.log_std_max - spec.log_std_min) *
                                                    (std::tanh(double{head(2 + k, b)}) + 1);
      const double u = head(k, b) + std::exp(log_std) * noise(k, b);
      const double z = (u - head(k, b)) / std::exp(log_std);
      const double a = std::tanh(u);
      EXPECT_NEAR(s.action(k, b), a, 1e-6);
      expected += -0.5 * z * z - log_std - 0.5 * std::log(2 * M_PI) -
                  std::log(kPolicyActionScale[k] * (1 - a * a));
    }
    // kSquashEpsilon = 1e-6 against scale (1 - a^2) >= 0.05 here: at most 2e-5 apart
    EXPECT_NEAR(s.log_prob[b], expected, 1e-4) << b;
  }
}

TEST(SquashedGaussian, DensityOfTheEnvActionIntegratesToOne) {
  // the density at a grid of env actions (push, turn): invert the squash to get the noise that
  // lands there, and sum exp(log pi) over the cells of [0, 1] x [-1, 1]
  const SacSpec spec;
  const int n = 400;
  Matrix head(4, n * n), noise(2, n * n);
  const float mean[2] = {0.4f, -0.3f}, raw_log_std[2] = {-0.45f, -0.3f};
  double cell = 1;
  for (int k = 0; k < 2; ++k) cell *= 2.0 * kPolicyActionScale[k] / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int b = i * n + j;
      const double a[2] = {-1 + (i + 0.5) * 2.0 / n, -1 + (j + 0.5) * 2.0 / n};
      for (int k = 0; k < 2; ++k) {
        const double log_std = spec.log_std_min + 0.5 * (spec.log_std_max - spec.log_std_min) *
                                                      (std::tanh(double{raw_log_std[k]}) + 1);
        head(k, b) = mean[k];
        head(2 + k, b) = raw_log_std[k];
        noise(k, b) = static_cast<float>((std::atanh(a[k]) - mean[k]) / std::exp(log_std));
      }
    }
  }
  SquashedSample s;
  squashed_gaussian_sample(spec, head, noise, s);
  const double total = s.log_prob.cast<double>().array().exp().sum() * cell;
  EXPECT_NEAR(total, 1.0, 2e-3);
}

TEST(SquashedGaussian, BackwardMatchesFiniteDifferences) {
  const SacSpec spec;
  const int n = 5;
  const Matrix head = test_head(n), noise = test_noise(n);
  Matrix action_gradient(2, n);
  for (int b = 0; b < n; ++b) action_gradient.col(b) << 0.7f - 0.3f * b, -1.2f + 0.5f * b;
  const float weight = 0.37f;
  const auto loss = [&](const Matrix& h) {
    SquashedSample s;
    squashed_gaussian_sample(spec, h, noise, s);
    return weight * s.log_prob.cast<double>().sum() +
           (action_gradient.array() * s.action.array()).cast<double>().sum();
  };
  SquashedSample s;
  squashed_gaussian_sample(spec, head, noise, s);
  Matrix gradient;
  squashed_gaussian_backward(spec, head, noise, s, action_gradient, weight, gradient);
  ASSERT_EQ(gradient.rows(), 4);
  for (int r = 0; r < 4; ++r) {
    for (int b = 0; b < n; ++b) {
      const float h = 1e-3f;
      Matrix plus = head, minus = head;
      plus(r, b) += h;
      minus(r, b) -= h;
      const double numeric = (loss(plus) - loss(minus)) / (2.0 * h);
      EXPECT_NEAR(gradient(r, b), numeric, 2e-3 * (1 + std::abs(numeric))) << r << "," << b;
    }
  }
}

}  // namespace
}  // namespace usv::rl

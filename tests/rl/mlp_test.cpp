// Tests rl/include/usvrl/nn/mlp.hpp, adam.hpp and gaussian.hpp: the paper's parameter count,
// gradients against finite differences, Adam against its closed form, and the Gaussian head
// against closed forms.
#include "usvrl/nn/mlp.hpp"

#include "usvrl/nn/adam.hpp"
#include "usvrl/nn/batched_forward.hpp"
#include "usvrl/nn/gaussian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace usv::rl {
namespace {

using MatrixD = Eigen::MatrixXd;
using VectorD = Eigen::VectorXd;

TEST(Mlp, PapersActorHasOneHundredEightyThousandFourHundredEightyTwoParameters) {
  const MlpSpec actor{{94, 512, 256, 2}, OutputActivation::kTanh};
  EXPECT_EQ(parameter_count(actor), 180482);
  Mlp<float> network(actor);
  EXPECT_EQ(network.parameters().size(), 180482);
  EXPECT_EQ(parameter_count(MlpSpec{{94, 512, 256, 1}}), 180225);  // the critic
  EXPECT_EQ(parameter_count(MlpSpec{{34, 512, 256, 2}}), 149762);  // single-line lidar input
}

// Loss L = 0.5 |W y - t|^2 on the network output y; its gradient dL/dy = W^T (W y - t).
double loss(Mlp<double>& net, const MatrixD& x, const MatrixD& mix, const MatrixD& target) {
  const MatrixD y = net.forward(x);
  return 0.5 * (mix * y - target).squaredNorm();
}

TEST(Mlp, BackwardMatchesFiniteDifferences) {
  for (const OutputActivation output : {OutputActivation::kLinear, OutputActivation::kTanh}) {
    Mlp<double> net(MlpSpec{{5, 7, 6, 3}, output});
    std::mt19937 random(1);
    std::uniform_real_distribution<double> unit(0, 1);
    net.initialise([&] { return unit(random); });
    for (int l = 0; l < net.layers(); ++l) net.bias(l).setRandom();
    const MatrixD x = MatrixD::Random(5, 11), mix = MatrixD::Random(2, 3),
                  target = MatrixD::Random(2, 11);
    net.zero_gradients();
    const MatrixD y = net.forward(x);
    net.backward(mix.transpose() * (mix * y - target));
    const VectorD analytic = net.gradients();
    constexpr double h = 1e-6;
    double worst = 0;
    for (Eigen::Index i = 0; i < net.parameters().size(); ++i) {
      const double saved = net.parameters()[i];
      net.parameters()[i] = saved + h;
      const double up = loss(net, x, mix, target);
      net.parameters()[i] = saved - h;
      const double down = loss(net, x, mix, target);
      net.parameters()[i] = saved;
      const double numeric = (up - down) / (2 * h);
      worst = std::max(worst, std::fabs(numeric - analytic[i]) / std::max(1.0, std::fabs(numeric)));
    }
    EXPECT_LT(worst, 1e-6);
  }
}

TEST(Mlp, BackwardAccumulatesUntilZeroed) {
  Mlp<double> net(MlpSpec{{3, 4, 2}});
  net.parameters().setRandom();
  const MatrixD x = MatrixD::Random(3, 5), g = MatrixD::Random(2, 5);
  net.forward(x);
  net.backward(g);
  const VectorD once = net.gradients();
  net.forward(x);
  net.backward(g);
  EXPECT_TRUE(net.gradients().isApprox(2 * once));
  net.zero_gradients();
  EXPECT_EQ(net.gradients().norm(), 0.0);
}

TEST(Adam, FirstStepsMatchTheClosedForm) {
  AdamSpec spec;
  spec.learning_rate = 0.01;
  Adam<double> adam(3, spec);
  VectorD p = VectorD::Zero(3), g(3);
  g << 2.0, -0.5, 1e-3;
  VectorD gradient = g;
  adam.step(p, gradient);
  // after one step m_hat = g and v_hat = g^2: each parameter moves by lr g / (|g| + eps)
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], -0.01 * g[i] / (std::fabs(g[i]) + 1e-8), 1e-12);
  // a constant gradient keeps m_hat = g and v_hat = g^2: the second step moves as far
  gradient = g;
  adam.step(p, gradient);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], -0.02 * g[i] / (std::fabs(g[i]) + 1e-8), 1e-12);
}

TEST(Adam, ClipsTheGlobalGradientNorm) {
  AdamSpec spec;
  spec.max_grad_norm = 0.5;
  Adam<double> adam(2, spec);
  VectorD p = VectorD::Zero(2), g(2);
  g << 3.0, 4.0;
  EXPECT_DOUBLE_EQ(adam.step(p, g), 5.0);
  EXPECT_NEAR(g.norm(), 0.5, 1e-9);
}

TEST(Gaussian, LogProbAndEntropyMatchClosedForms) {
  MatrixD mean(2, 3), action(2, 3);
  mean << 0.1, 0.2, -0.3, 0.5, 0.0, 1.0;
  action << 0.3, -0.2, -0.3, 0.0, 1.0, 1.5;
  VectorD log_std(2);
  log_std << std::log(0.5), std::log(1.5);
  const auto lp = gaussian_log_prob(action, mean, log_std);
  for (int n = 0; n < 3; ++n) {
    double expected = 0;
    for (int d = 0; d < 2; ++d) {
      const double s = std::exp(log_std[d]);
      expected += -0.5 * std::pow((action(d, n) - mean(d, n)) / s, 2) - std::log(s) -
                  0.5 * std::log(2 * M_PI);
    }
    EXPECT_NEAR(lp[n], expected, 1e-12);
  }
  EXPECT_NEAR(gaussian_entropy(log_std),
              0.5 * std::log(2 * M_PI * M_E * 0.25) + 0.5 * std::log(2 * M_PI * M_E * 2.25), 1e-12);
  // gradients against finite differences
  const MatrixD grad_mean = gaussian_log_prob_grad_mean(action, mean, log_std);
  const MatrixD grad_log_std = gaussian_log_prob_grad_log_std(action, mean, log_std);
  constexpr double h = 1e-6;
  for (int d = 0; d < 2; ++d) {
    MatrixD up = mean, down = mean;
    up.row(d).array() += h;
    down.row(d).array() -= h;
    const Eigen::RowVectorXd numeric =
        (gaussian_log_prob(action, up, log_std) - gaussian_log_prob(action, down, log_std)) /
        (2 * h);
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(numeric[n], grad_mean(d, n), 1e-6);
    VectorD s_up = log_std, s_down = log_std;
    s_up[d] += h;
    s_down[d] -= h;
    const Eigen::RowVectorXd numeric_s =
        (gaussian_log_prob(action, mean, s_up) - gaussian_log_prob(action, mean, s_down)) / (2 * h);
    for (int n = 0; n < 3; ++n) EXPECT_NEAR(numeric_s[n], grad_log_std(d, n), 1e-6);
  }
}

// The trainer's rollout inference runs in blocks on every thread; PPO's first epoch relies on it
// being bitwise forward()'s (its ratio must be exactly 1), for any thread count.
TEST(BatchedForward, IsBitwiseTheFullForwardForAnyThreadCount) {
  Eigen::setNbThreads(1);  // the learner's setting: products on fixed shapes
  Mlp<float> net(MlpSpec{{94, 512, 256, 2}, OutputActivation::kTanh});
  std::uint32_t state = 7;
  net.initialise([&state] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  });
  for (const int n : {1, 255, 257, 3000}) {
    const Eigen::MatrixXf x = Eigen::MatrixXf::Random(94, n);
    const Eigen::MatrixXf full = net.forward(x);
    for (const int threads : {1, 2, 3}) {
      BatchedForward batched;
      Eigen::MatrixXf out;
      batched.run(net, x, out, threads);
      ASSERT_EQ(out.cols(), n);
      EXPECT_EQ(std::memcmp(out.data(), full.data(), sizeof(float) * full.size()), 0)
          << n << " columns, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace usv::rl

// USV_ASSERT (usv/assert.hpp): on in Debug and sanitizer builds, where a broken invariant at an
// API boundary aborts naming it; compiled out in Release, where its condition is not evaluated.
#include "usv/assert.hpp"

#include "usvrl/nn/adam.hpp"
#include "usvrl/nn/mlp.hpp"
#include "usvrl/sac/sac.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

TEST(Assert, EvaluatedOnlyWhereAssertionsAreOn) {
  int evaluations = 0;
  const auto holds = [&] {
    ++evaluations;
    return true;
  };
  USV_ASSERT(holds(), "always holds");
#if defined(USV_ASSERTIONS) && USV_ASSERTIONS
  EXPECT_EQ(evaluations, 1);
  EXPECT_DEATH(USV_ASSERT(evaluations == 2, "a test of the macro"),
               "USV_ASSERT\\(evaluations == 2\\) failed: a test of the macro");
#else
  EXPECT_EQ(evaluations, 0);
#endif
}

#if defined(USV_ASSERTIONS) && USV_ASSERTIONS
TEST(Assert, GuardsTheLearnersApiBoundaries) {
  usv::rl::Mlp<float> mlp(usv::rl::MlpSpec{{3, 4, 2}});
  const Eigen::MatrixXf wrong_rows = Eigen::MatrixXf::Zero(5, 1);
  EXPECT_DEATH(mlp.forward(wrong_rows), "Mlp::forward: input rows");
  Eigen::MatrixXf nan_input = Eigen::MatrixXf::Zero(3, 1);
  nan_input(1, 0) = std::nanf("");
  EXPECT_DEATH(mlp.forward(nan_input), "Mlp::forward: non-finite input");

  usv::rl::Adam<float> adam(4, usv::rl::AdamSpec{});
  Eigen::VectorXf parameters = Eigen::VectorXf::Zero(4), gradients = Eigen::VectorXf::Zero(3);
  EXPECT_DEATH(adam.step(parameters, gradients), "Adam::step: parameter or gradient size");

  usv::rl::ReplayBuffer buffer(2, 2, 4);
  const std::vector<float> observation{0.0f, std::nanf("")}, action{0.0f, 0.0f};
  EXPECT_DEATH(buffer.add(observation.data(), action.data(), 0.0f, action.data(), false),
               "ReplayBuffer::add: non-finite transition");
}
#else
TEST(Assert, GuardsTheLearnersApiBoundaries) {
  GTEST_SKIP() << "assertions are compiled out in this build (Release): see the asan preset";
}
#endif

}  // namespace

// Expert labels (usvrl/ppo/trainer.hpp TrainSpec::label_worlds, docs/learner.md#expert-labels):
// the scripted expert, which knows the map, answers in the states the policy's own driving
// reaches. A memoryless policy cannot see a gap beyond its lidar, and the expert's demonstrations
// never show the states it gets into while searching for one (a boat along a fence, facing the
// wrong way); cloning only those leaves it to PPO's exploration. DAgger (Ross, Gordon and
// Bagnell, 2011) labels the learner's own states instead, and the labels join the bc term's
// samples. Every label_stride_-th world (W / label_worlds) is labelled at every step, so the labels
// are the same for any thread or rank count, rank after rank in world order.
#include "usvrl/planners/expert.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <string>

namespace usv::rl {

void Trainer::start_labeller(const ScenarioSpec& scenario) {
  labeller_.reset();
  if (spec_.label_worlds <= 0) return;
  if (spec_.demo_mode != DemoMode::kBc) {
    throw InputError("train: expert labels (label_worlds) enter the bc term: they need bc mode");
  }
  if (spec_.label_capacity < 1) {
    throw InputError("train: expert labels need a label_capacity of at least 1");
  }
  // with rho = 0 or lambda_0 = 0 there is no bc term, and the run stays bitwise plain PPO
  if (spec_.demo_fraction <= 0 || spec_.bc_weight <= 0) return;
  const int W = spec_.worlds, local = collector_.worlds();
  label_stride_ = std::max(1, W / spec_.label_worlds);
  if (ranks() > 1 && local % label_stride_ != 0) {
    throw InputError("train: the " + std::to_string(local) + " worlds of each rank do not hold " +
                     "an equal share of the labelled worlds (every " +
                     std::to_string(label_stride_) + "th; the profile's [demos] label_worlds)");
  }
  labeller_ = std::make_unique<ExpertPilot>(collector_.env(), scenario);
  if (label_observations_raw_.cols() != spec_.label_capacity) {
    label_observations_raw_.resize(obs_dim_, spec_.label_capacity);
    label_actions_.resize(kActionDim, spec_.label_capacity);
  }
}

void Trainer::label_states(const Matrix& raw) {
  const int local = (collector_.worlds() + label_stride_ - 1) / label_stride_, D = obs_dim_;
  // one label per column: the observation, then the action in policy space
  label_rows_.resize(D + kActionDim, local);
  const BatchEnv& env = collector_.env();
  const int team = std::max(1, std::min(spec_.threads, local));
  // the field's Dijkstra pass at an episode's start costs far more than a step's rollouts
#pragma omp parallel for num_threads(team) schedule(dynamic, 4) if (team > 1)
  for (int k = 0; k < local; ++k) {
    const int w = k * label_stride_;
    const float env_action[kActionDim] = {1.0f, static_cast<float>(labeller_->turn(env, w))};
    float action[kActionDim];
    env_to_policy_action(env_action, action);
    label_rows_.col(k).head(D) = raw.col(w);
    label_rows_(D, k) = action[0];
    label_rows_(D + 1, k) = action[1];
  }
  const Matrix* all = &label_rows_;
  if (ranks() > 1) {
    label_gathered_.resize(D + kActionDim, static_cast<Eigen::Index>(local) * ranks());
    spec_.comm->allgather(label_rows_.data(), static_cast<std::size_t>(label_rows_.size()),
                          label_gathered_.data());
    all = &label_gathered_;
  }
  const Eigen::Index capacity = label_observations_raw_.cols();
  for (Eigen::Index k = 0; k < all->cols(); ++k) {
    const Eigen::Index at = labels_written_++ % capacity;
    label_observations_raw_.col(at) = all->col(k).head(D);
    label_actions_.col(at) = all->col(k).tail(kActionDim);
  }
}

}  // namespace usv::rl

// One SAC gradient step (rl/include/usvrl/sac/sac.hpp): the soft Bellman target, twin critics, the
// reparameterised actor loss, the temperature and the Polyak-averaged targets.
#include "usvrl/sac/sac.hpp"

#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl {
namespace {

MlpSpec critic_spec(int obs_dim, int action_dim, const std::vector<int>& hidden) {
  MlpSpec s{{obs_dim + action_dim}, OutputActivation::kLinear};
  s.sizes.insert(s.sizes.end(), hidden.begin(), hidden.end());
  s.sizes.push_back(1);
  return s;
}

MlpSpec actor_spec(int obs_dim, int action_dim, const std::vector<int>& hidden) {
  MlpSpec s{{obs_dim}, OutputActivation::kLinear};
  s.sizes.insert(s.sizes.end(), hidden.begin(), hidden.end());
  s.sizes.push_back(2 * action_dim);  // mean rows, then raw log-std rows
  return s;
}

AdamSpec adam(double learning_rate) { return AdamSpec{learning_rate, 0.9, 0.999, 1e-8, 0.0}; }

void fill_normal(Matrix& noise, std::uint64_t seed, SacDraw draw, long long gradient_step) {
  Rng rng(seed, kSacLearnerKey + static_cast<std::uint32_t>(draw),
          static_cast<std::uint32_t>(static_cast<unsigned long long>(gradient_step) >> 32),
          static_cast<std::uint32_t>(gradient_step), RngStream::kPolicy);
  for (Eigen::Index i = 0; i < noise.size(); ++i) {
    noise.data()[i] = static_cast<float>(rng.normal());
  }
}

// A 1 x n network output as a row without a copy.
Eigen::Map<const RowVector> row(const Matrix& output) {
  return Eigen::Map<const RowVector>(output.data(), output.cols());
}

// [observations; actions] into the critics' input.
void join(const Matrix& observations, const Matrix& actions, Matrix& obs_action) {
  obs_action.topRows(observations.rows()) = observations;
  obs_action.bottomRows(actions.rows()) = actions;
}

// One critic's regression on the targets: returns mean (q - y)^2.
double fit_critic(Mlp<float>& q, Adam<float>& optimiser, const Matrix& obs_action,
                  const RowVector& targets, Matrix& q_gradient, double* mean_q) {
  q.zero_gradients();
  const Matrix& value = q.forward(obs_action);
  const float scale = 2.0f / static_cast<float>(targets.size());
  q_gradient = (value - targets) * scale;
  const double loss = (value - targets).squaredNorm() / static_cast<double>(targets.size());
  if (mean_q != nullptr) *mean_q = value.mean();
  q.backward(q_gradient);
  optimiser.step(q.parameters(), q.gradients());
  return loss;
}

}  // namespace

SacModel::SacModel(int obs_dim, int num_actions, const SacSpec& spec, std::uint64_t seed)
    : actor(actor_spec(obs_dim, num_actions, spec.hidden)),
      q1(critic_spec(obs_dim, num_actions, spec.hidden)),
      q2(critic_spec(obs_dim, num_actions, spec.hidden)),
      q1_target(critic_spec(obs_dim, num_actions, spec.hidden)),
      q2_target(critic_spec(obs_dim, num_actions, spec.hidden)),
      actor_optimiser(actor.parameters().size(), adam(spec.actor_learning_rate)),
      q1_optimiser(q1.parameters().size(), adam(spec.critic_learning_rate)),
      q2_optimiser(q2.parameters().size(), adam(spec.critic_learning_rate)),
      alpha_optimiser(1, adam(spec.alpha_learning_rate)),
      log_alpha(Vector::Constant(1, static_cast<float>(std::log(spec.initial_alpha)))),
      action_dim(num_actions) {
  const auto init = [seed](Mlp<float>& net, std::uint32_t index, float output_scale) {
    Rng rng(seed, kSacLearnerKey + 8 + index, 0, 0, RngStream::kPolicy);
    net.initialise([&rng] { return rng.uniform(); }, output_scale);
  };
  init(actor, 0, 0.01f);
  init(q1, 1, 1.0f);
  init(q2, 2, 1.0f);
  q1_target.parameters() = q1.parameters();
  q2_target.parameters() = q2.parameters();
}

SacWorkspace::SacWorkspace(int obs_dim, int action_dim, int batch)
    : sample(obs_dim, action_dim, batch),
      noise(action_dim, batch),
      obs_action(obs_dim + action_dim, batch),
      head(2 * action_dim, batch),
      head_gradient(2 * action_dim, batch),
      action_gradient(action_dim, batch),
      q_gradient{Matrix(1, batch), Matrix(1, batch)},
      input_gradient{Matrix(obs_dim + action_dim, batch), Matrix(obs_dim + action_dim, batch)},
      targets(batch),
      alpha_gradient(1) {}

void sac_critic_targets(const ConstRow& rewards, const ConstRow& terminal, const ConstRow& next_q1,
                        const ConstRow& next_q2, const ConstRow& next_log_prob, double gamma,
                        double alpha, RowVector& targets) {
  const float g = static_cast<float>(gamma), a = static_cast<float>(alpha);
  targets.resize(rewards.size());
  for (Eigen::Index b = 0; b < rewards.size(); ++b) {
    const float soft_value = std::min(next_q1[b], next_q2[b]) - a * next_log_prob[b];
    targets[b] = rewards[b] + g * (1.0f - terminal[b]) * soft_value;
  }
}

void soft_update(const Vector& source, double tau, Vector& target) {
  const float t = static_cast<float>(tau);
  target = t * source + (1.0f - t) * target;
}

double alpha_loss_gradient(const RowVector& log_prob, double target_entropy, double alpha) {
  const double mean_log_prob = log_prob.cast<double>().mean();
  return -alpha * (mean_log_prob + target_entropy);
}

SacStats sac_update(const SacSpec& spec, SacModel& model, const ReplayBuffer& buffer,
                    std::uint64_t seed, long long gradient_step, SacWorkspace& w, int threads) {
  SacStats stats;
  const int m = model.action_dim;
  const auto batch = static_cast<float>(w.sample.rewards.size());
  const double alpha = model.alpha();
  Mlp<float>* critics[2] = {&model.q1, &model.q2};
  Mlp<float>* targets[2] = {&model.q1_target, &model.q2_target};
  Adam<float>* optimisers[2] = {&model.q1_optimiser, &model.q2_optimiser};
  // the twin critics are independent: each runs whole on one thread (Eigen single-threaded), so
  // the result is bitwise the same for any `threads`
  const int team = std::clamp(threads, 1, 2);
  sample_replay(buffer, seed, gradient_step, w.sample);

  // soft Bellman target from fresh next actions under the current actor and the target critics
  w.head = model.actor.forward(w.sample.next_observations);
  fill_normal(w.noise, seed, SacDraw::kNextNoise, gradient_step);
  squashed_gaussian_sample(spec, w.head, w.noise, w.squashed);
  join(w.sample.next_observations, w.squashed.action, w.obs_action);
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
  for (int c = 0; c < 2; ++c) targets[c]->forward(w.obs_action);
  sac_critic_targets(w.sample.rewards, w.sample.terminal, row(targets[0]->output()),
                     row(targets[1]->output()), w.squashed.log_prob, spec.gamma, alpha, w.targets);

  // twin critics on the stored actions, then their targets by Polyak averaging (the actor below
  // reads the critics, never the targets)
  join(w.sample.observations, w.sample.actions, w.obs_action);
  double losses[2] = {0, 0}, mean_q[2] = {0, 0};
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
  for (int c = 0; c < 2; ++c) {
    losses[c] = fit_critic(*critics[c], *optimisers[c], w.obs_action, w.targets, w.q_gradient[c],
                           &mean_q[c]);
    soft_update(critics[c]->parameters(), spec.tau, targets[c]->parameters());
  }
  stats.critic_loss = losses[0] + losses[1];
  stats.mean_q = mean_q[0];

  // actor: minimise mean(alpha log pi - min(q1, q2)) over reparameterised actions
  w.head = model.actor.forward(w.sample.observations);
  fill_normal(w.noise, seed, SacDraw::kActorNoise, gradient_step);
  squashed_gaussian_sample(spec, w.head, w.noise, w.squashed);
  join(w.sample.observations, w.squashed.action, w.obs_action);
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
  for (int c = 0; c < 2; ++c) critics[c]->forward(w.obs_action);
  const Matrix& q1 = model.q1.output();
  const Matrix& q2 = model.q2.output();
  // the smaller critic of each sample carries the gradient; the critics' own gradients are not
  // touched (backward_to_input)
  w.q_gradient[0] = (q1.array() <= q2.array()).select(-1.0f / batch, Matrix::Zero(1, q1.cols()));
  w.q_gradient[1] = (q1.array() <= q2.array()).select(Matrix::Zero(1, q1.cols()), -1.0f / batch);
  double min_q = 0;
  for (Eigen::Index b = 0; b < q1.cols(); ++b) min_q += std::min(q1(0, b), q2(0, b));
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
  for (int c = 0; c < 2; ++c) critics[c]->backward_to_input(w.q_gradient[c], w.input_gradient[c]);
  w.action_gradient = w.input_gradient[0].bottomRows(m) + w.input_gradient[1].bottomRows(m);
  squashed_gaussian_backward(spec, w.head, w.noise, w.squashed, w.action_gradient,
                             static_cast<float>(alpha) / batch, w.head_gradient);
  model.actor.zero_gradients();
  model.actor.backward(w.head_gradient);
  model.actor_optimiser.step(model.actor.parameters(), model.actor.gradients());
  const double mean_log_prob = w.squashed.log_prob.cast<double>().mean();
  stats.entropy = -mean_log_prob;
  stats.actor_loss = alpha * mean_log_prob - min_q / batch;

  // temperature (CleanRL: log alpha by Adam at its own rate)
  if (spec.autotune) {
    w.alpha_gradient[0] =
        static_cast<float>(alpha_loss_gradient(w.squashed.log_prob, spec.target_entropy, alpha));
    model.alpha_optimiser.step(model.log_alpha, w.alpha_gradient);
  }
  stats.alpha = model.alpha();
  return stats;
}

}  // namespace usv::rl

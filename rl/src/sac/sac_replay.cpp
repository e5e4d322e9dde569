// The SAC replay buffer (rl/include/usvrl/sac/sac.hpp): a preallocated ring of transitions in
// columns, and uniform minibatches drawn by the counter-based Rng.
#include "usvrl/sac/sac.hpp"

#include "usv/assert.hpp"
#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl {

ReplayBuffer::ReplayBuffer(int obs_dim, int action_dim, long long slots)
    : observations(obs_dim, slots),
      actions(action_dim, slots),
      rewards(slots),
      next_observations(obs_dim, slots),
      terminal(slots),
      capacity(slots) {
  if (slots < 1) throw InputError("sac: buffer_size must be at least 1");
}

void ReplayBuffer::add(const float* observation, const float* action, float reward,
                       const float* next_observation, bool terminated) {
  USV_ASSERT(observation != nullptr && action != nullptr && next_observation != nullptr,
             "ReplayBuffer::add: null transition");
  USV_ASSERT(next >= 0 && next < capacity, "ReplayBuffer::add: ring index out of range");
  const auto finite = [](float x) { return std::isfinite(x); };
  const Eigen::Index d = observations.rows(), m = actions.rows();
  USV_ASSERT(std::isfinite(reward) && std::all_of(observation, observation + d, finite) &&
                 std::all_of(action, action + m, finite) &&
                 std::all_of(next_observation, next_observation + d, finite),
             "ReplayBuffer::add: non-finite transition");
  const Eigen::Index i = static_cast<Eigen::Index>(next);
  std::copy_n(observation, d, observations.col(i).data());
  std::copy_n(action, m, actions.col(i).data());
  rewards[i] = reward;
  std::copy_n(next_observation, d, next_observations.col(i).data());
  terminal[i] = terminated ? 1.0f : 0.0f;
  next = next + 1 == capacity ? 0 : next + 1;
  size = std::min(size + 1, capacity);
}

ReplaySample::ReplaySample(int obs_dim, int action_dim, int batch)
    : observations(obs_dim, batch),
      actions(action_dim, batch),
      next_observations(obs_dim, batch),
      rewards(batch),
      terminal(batch),
      indices(static_cast<std::size_t>(batch)) {}

void sample_replay(const ReplayBuffer& buffer, std::uint64_t seed, long long gradient_step,
                   ReplaySample& sample) {
  Rng rng(seed, kSacLearnerKey + static_cast<std::uint32_t>(SacDraw::kIndices),
          static_cast<std::uint32_t>(static_cast<unsigned long long>(gradient_step) >> 32),
          static_cast<std::uint32_t>(gradient_step), RngStream::kPolicy);
  USV_ASSERT(buffer.size > 0 && buffer.size <= buffer.capacity,
             "sample_replay: empty buffer or size beyond capacity");
  USV_ASSERT(sample.observations.rows() == buffer.observations.rows() &&
                 sample.actions.rows() == buffer.actions.rows() &&
                 sample.observations.cols() == static_cast<Eigen::Index>(sample.indices.size()),
             "sample_replay: sample shapes differ from the buffer's");
  const auto size = static_cast<std::uint64_t>(buffer.size);
  for (std::size_t b = 0; b < sample.indices.size(); ++b) {
    // the top bits of a 64-bit product: uniform over [0, size) for any size below 2^32
    const auto i = static_cast<Eigen::Index>((std::uint64_t{rng.next_u32()} * size) >> 32);
    sample.indices[b] = i;
    const auto c = static_cast<Eigen::Index>(b);
    sample.observations.col(c) = buffer.observations.col(i);
    sample.actions.col(c) = buffer.actions.col(i);
    sample.rewards[c] = buffer.rewards[i];
    sample.next_observations.col(c) = buffer.next_observations.col(i);
    sample.terminal[c] = buffer.terminal[i];
  }
}

}  // namespace usv::rl

#pragma once
// PpoTrace (usvrl/ppo/ppo.hpp) of one update, from the actor before and after it: the trainer
// takes a snapshot of its batches, runs the update, and compares. Nothing here enters the update.

#include "usvrl/ppo/ppo.hpp"

#include <vector>

namespace usv::rl::trace {

/// The actor's mean actions and log-probabilities of the recorded actions, per batch.
struct Snapshot {
  std::vector<Matrix> mean;
  std::vector<RowVector> log_prob;
};

Snapshot snapshot(ActorCritic& model, const std::vector<const Rollout*>& batches);

/// Writes `trace` from the snapshots before and after the update and the batches' value targets
/// (returns and advantages as the trainer passed them: before any z-scoring).
void write(const PpoSpec& spec, const Snapshot& before, const Snapshot& after,
           const Vector& log_std_before, const std::vector<const Rollout*>& batches,
           const std::vector<const RowVector*>& returns,
           const std::vector<const RowVector*>& advantages, PpoTrace& trace);

}  // namespace usv::rl::trace

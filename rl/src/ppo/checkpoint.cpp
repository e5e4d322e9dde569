// Trainer checkpoints (docs/learner.md): "USVCKPT1", the learner's whole state, checksummed and
// written atomically, so a killed run resumes from its last complete checkpoint.
#include "io/binary_io.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace usv::rl {
namespace {

constexpr char kCheckpointMagic[8] = {'U', 'S', 'V', 'C', 'K', 'P', 'T', '1'};
// 2 adds the expert's labels; a version-1 file (none) still loads
constexpr std::uint32_t kCheckpointVersion = 2;

template <class V>
void put_vector(std::string& out, const V& v) {
  binary::put(out, static_cast<std::uint64_t>(v.size()));
  binary::put_array(out, v.data(), static_cast<std::size_t>(v.size()));
}

// Reads a vector that must have `size` entries, all finite.
template <class V>
void get_vector(binary::Reader& r, V& v, Eigen::Index size, const std::string& field) {
  const auto n = r.get<std::uint64_t>(field + " size");
  if (n != static_cast<std::uint64_t>(size)) {
    throw InputError(r.source() + ": " + field + ": " + std::to_string(n) +
                     " values, the run needs " + std::to_string(size));
  }
  v.resize(size);
  r.get_array(v.data(), static_cast<std::size_t>(size), field);
  if (!v.allFinite()) throw InputError(r.source() + ": " + field + ": non-finite value");
}

void put_adam(std::string& out, const Adam<float>& a) {
  binary::put(out, static_cast<std::int64_t>(a.steps()));
  put_vector(out, a.first_moment());
  put_vector(out, a.second_moment());
}

struct AdamState {
  std::int64_t steps = 0;
  Vector m, v;
};

AdamState get_adam(binary::Reader& r, Eigen::Index size, const std::string& field) {
  AdamState s;
  s.steps = r.get<std::int64_t>(field + ".steps");
  get_vector(r, s.m, size, field + ".first_moment");
  get_vector(r, s.v, size, field + ".second_moment");
  return s;
}

void restore(Adam<float>& a, AdamState& s) {
  a.set_steps(s.steps);
  a.first_moment() = std::move(s.m);
  a.second_moment() = std::move(s.v);
}

}  // namespace

void Trainer::save_checkpoint(const std::string& path, const std::string& config) const {
  std::string out(kCheckpointMagic, sizeof kCheckpointMagic);
  binary::put(out, kCheckpointVersion);
  binary::put_string(out, config);
  binary::put(out, static_cast<std::int32_t>(phase_));
  binary::put(out, static_cast<std::int64_t>(steps_));
  binary::put(out, static_cast<std::int32_t>(updates_));
  binary::put(out, static_cast<std::int32_t>(phase_updates_));
  binary::put(out, static_cast<std::uint64_t>(next_demo_));
  binary::put(out, wall_offset_);
  put_vector(out, model_.actor.parameters());
  put_vector(out, model_.critic.parameters());
  put_vector(out, model_.log_std);
  put_adam(out, model_.actor_optimiser);
  put_adam(out, model_.critic_optimiser);
  put_adam(out, model_.log_std_optimiser);
  const ObservationNormalizer& norm = model_.obs_norm;
  binary::put(out, static_cast<std::uint8_t>(norm.enabled));
  binary::put(out, norm.count);
  put_vector(out, norm.mean);
  put_vector(out, norm.variance);
  // the expert's labels, so that a resumed run's bc term has them (the ring's filled columns)
  const Eigen::Index kept = std::min<Eigen::Index>(labels_written_, label_observations_raw_.cols());
  binary::put(out, static_cast<std::int64_t>(labels_written_));
  binary::put(out, static_cast<std::int64_t>(label_observations_raw_.cols()));
  binary::put_array(out, label_observations_raw_.data(), static_cast<std::size_t>(kept * obs_dim_));
  binary::put_array(out, label_actions_.data(), static_cast<std::size_t>(kept * kActionDim));
  binary::seal(out);
  write_file_atomic(path, out);
}

void Trainer::load_checkpoint(const std::string& path, const std::string& config) {
  const std::string bytes = binary::read_file_bytes(path);
  const std::size_t body = binary::unseal(bytes, sizeof kCheckpointMagic + 4, path);
  if (bytes.compare(0, sizeof kCheckpointMagic, kCheckpointMagic, sizeof kCheckpointMagic) != 0) {
    throw InputError(path + ": magic: not a usv checkpoint (expected USVCKPT1)");
  }
  binary::Reader r(bytes, body, path);
  r.get<std::uint64_t>("magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version != 1 && version != kCheckpointVersion) {
    throw InputError(path + ": version: " + std::to_string(version) +
                     " unsupported (expected 1 or 2)");
  }
  const std::string stored_config = r.get_string("config");
  if (stored_config != config) {
    throw InputError(path + ": config: the checkpoint is of another run (\"" + stored_config +
                     "\"; this run is \"" + config + "\")");
  }
  // everything is read into temporaries first: a refused file changes nothing
  const int phase = r.get<std::int32_t>("phase");
  const long long steps = r.get<std::int64_t>("steps");
  const int updates = r.get<std::int32_t>("updates");
  const int phase_updates = r.get<std::int32_t>("phase_updates");
  const auto next_demo = r.get<std::uint64_t>("next_demo");
  const double wall = r.get<double>("wall_seconds");
  if (phase < 0 || steps < 0 || updates < 0 || phase_updates < 0 || !std::isfinite(wall)) {
    throw InputError(path + ": counters: negative or non-finite");
  }
  Vector actor, critic, log_std;
  get_vector(r, actor, model_.actor.parameters().size(), "actor");
  get_vector(r, critic, model_.critic.parameters().size(), "critic");
  get_vector(r, log_std, model_.log_std.size(), "log_std");
  AdamState actor_adam = get_adam(r, actor.size(), "actor_optimiser");
  AdamState critic_adam = get_adam(r, critic.size(), "critic_optimiser");
  AdamState log_std_adam = get_adam(r, log_std.size(), "log_std_optimiser");
  ObservationNormalizer norm = model_.obs_norm;
  norm.enabled = r.get<std::uint8_t>("obs_norm.enabled") != 0;
  norm.count = r.get<double>("obs_norm.count");
  get_vector(r, norm.mean, obs_dim_, "obs_norm.mean");
  get_vector(r, norm.variance, obs_dim_, "obs_norm.variance");
  long long labels_written = 0;
  Matrix label_observations = label_observations_raw_, label_actions = label_actions_;
  if (version >= 2) {
    labels_written = r.get<std::int64_t>("labels.written");
    const auto capacity = r.get<std::int64_t>("labels.capacity");
    if (labels_written < 0 || capacity != label_observations_raw_.cols()) {
      throw InputError(path + ": labels: " + std::to_string(labels_written) + " written into " +
                       std::to_string(capacity) + " columns; this run keeps " +
                       std::to_string(label_observations_raw_.cols()));
    }
    const Eigen::Index kept = std::min<Eigen::Index>(labels_written, capacity);
    r.get_array(label_observations.data(), static_cast<std::size_t>(kept * obs_dim_),
                "labels.observations");
    r.get_array(label_actions.data(), static_cast<std::size_t>(kept * kActionDim),
                "labels.actions");
    if (!label_observations.leftCols(kept).allFinite() ||
        !label_actions.leftCols(kept).allFinite()) {
      throw InputError(path + ": labels: non-finite value");
    }
  }
  if (r.offset() != body) throw InputError(path + ": trailing bytes after the last field");

  phase_ = phase;
  steps_ = steps;
  updates_ = updates;
  phase_updates_ = phase_updates;
  next_demo_ = static_cast<std::size_t>(next_demo);
  wall_offset_ = wall;
  model_.actor.parameters() = std::move(actor);
  model_.critic.parameters() = std::move(critic);
  model_.log_std = std::move(log_std);
  restore(model_.actor_optimiser, actor_adam);
  restore(model_.critic_optimiser, critic_adam);
  restore(model_.log_std_optimiser, log_std_adam);
  model_.obs_norm = std::move(norm);
  labels_written_ = labels_written;
  label_observations_raw_ = std::move(label_observations);
  label_actions_ = std::move(label_actions);
  resumed_ = true;
}

}  // namespace usv::rl

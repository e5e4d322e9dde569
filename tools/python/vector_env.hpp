#pragma once
// usv.VectorEnv: the engine's BatchEnv behind Gymnasium's vector-env semantics, its buffers
// handed out as NumPy views (docs/python.md).

#include "bindings.hpp"

#include "usv/env.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace usv::python {

/// One engine and the buffer the binding adds to it. Every view holds a reference to it (the
/// views' base), so arrays stay valid memory as long as any of them lives.
struct Engine {
  Engine(const ScenarioSpec& scenario, const EnvConfig& config);
  BatchEnv env;
  std::vector<std::uint8_t> ended;  // [num_worlds] terminated | truncated of the last step
};

class VectorEnv {
 public:
  VectorEnv(const std::string& scenario, int num_worlds, std::uint64_t seed, int threads,
            const std::vector<std::string>& set);

  /// (obs, info): new episodes in every world (BatchEnv::reset). A seed first rebuilds the
  /// engine with that seed (new buffers, new views) unless the engine has that seed and has not
  /// been reset or stepped, so reset(seed=s) always shows what a C++ BatchEnv of seed s shows
  /// after its first reset(), as `usv eval` runs it.
  py::tuple reset(std::optional<std::uint64_t> seed);
  /// (obs, reward, terminated, truncated, info); the GIL is released while the engine steps.
  py::tuple step(const py::object& actions);
  /// C++ stepping of this env through `action_sets` [k, num_worlds, 2] in turn for `steps` steps,
  /// no Python per step, counting ended episodes as a learner would: (seconds, episodes).
  std::pair<double, long long> step_loop(const py::object& action_sets, long long steps);
  void close() { closed_ = true; }

  int num_worlds() const { return config_.num_worlds; }
  int threads() const { return config_.num_threads; }
  std::uint64_t seed() const { return config_.seed; }
  const EnvSpec& spec() const { return engine_->env.spec(); }
  const std::string& scenario_path() const { return scenario_.source; }
  std::uint64_t state_hash() const;
  py::object invalid_actions() const { return invalid_actions_; }
  py::object final_obs() const { return final_obs_; }

 private:
  void start_engine(std::uint64_t seed);
  py::dict step_info() const;
  /// actions as float32 [num_worlds, 2], converted only if they are not that already
  py::array_t<float, py::array::c_style | py::array::forcecast> checked_actions(
      const py::object& actions) const;
  void check_open() const;

  ScenarioSpec scenario_;
  EnvConfig config_;
  std::shared_ptr<Engine> engine_;
  bool pristine_ = true;  // the engine not reset or stepped since it was built
  bool closed_ = false;
  std::atomic<bool> busy_{false};  // a step in progress (the GIL is released during it)
  // views of engine_'s buffers, built once per engine
  py::object obs_, final_obs_, reward_, terminated_, truncated_, ended_, episodes_,
      invalid_actions_;
};

/// The dtype of BatchEnv::episode_records(): r (return), l (length), outcome (usv.OUTCOMES),
/// terms (each reward term summed, usv.REWARD_TERMS order), path_length [m],
/// collision_obstacle (-1 if none), at the struct's own offsets.
py::dtype episode_dtype();

}  // namespace usv::python

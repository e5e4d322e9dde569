// usv.VectorEnv (vector_env.hpp): engine lifetime, views, reset and step.
#include "vector_env.hpp"

#include "arrays.hpp"
#include "usvrl/policy/traffic_pilots.hpp"

#include "usv/state.hpp"

#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <type_traits>

namespace usv::python {

namespace {

// A step in progress, so a second thread's step (possible while the GIL is released) is refused
// rather than racing on the engine's buffers.
class BusyGuard {
 public:
  explicit BusyGuard(std::atomic<bool>& busy) : busy_(busy) {
    bool idle = false;
    if (!busy_.compare_exchange_strong(idle, true)) {
      throw std::runtime_error(
          "usv.VectorEnv: another thread is stepping or resetting this env; step one env from "
          "one thread at a time");
    }
  }
  ~BusyGuard() { busy_ = false; }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::atomic<bool>& busy_;
};

void mark_ended(Engine& e) {
  const std::uint8_t* done = e.env.terminated();
  const std::uint8_t* cut = e.env.truncated();
  for (std::size_t w = 0; w < e.ended.size(); ++w) e.ended[w] = done[w] | cut[w];
}

}  // namespace

Engine::Engine(const ScenarioSpec& scenario, const EnvConfig& config)
    : env(scenario, config), ended(static_cast<std::size_t>(config.num_worlds), 0) {
  rl::attach_traffic_pilots(env, config.num_threads);
}

py::dtype episode_dtype() {
  static_assert(std::is_standard_layout_v<EpisodeRecord>);
  static_assert(sizeof(Outcome) == 1);
  const std::string terms = "(" + std::to_string(kNumRewardTerms) + ",)<f4";
  return py::dtype(
      py::make_tuple("r", "l", "outcome", "terms", "path_length", "collision_obstacle"),
      py::make_tuple("<f4", "<i4", "u1", terms, "<f4", "<i4"),
      py::make_tuple(offsetof(EpisodeRecord, episode_return), offsetof(EpisodeRecord, length),
                     offsetof(EpisodeRecord, outcome), offsetof(EpisodeRecord, terms),
                     offsetof(EpisodeRecord, path_length),
                     offsetof(EpisodeRecord, collision_obstacle)),
      sizeof(EpisodeRecord));
}

VectorEnv::VectorEnv(const std::string& scenario, int num_worlds, std::uint64_t seed, int threads,
                     const std::vector<std::string>& set) {
  if (num_worlds < 1) throw py::value_error("usv.VectorEnv: num_worlds must be at least 1");
  if (threads < 1) throw py::value_error("usv.VectorEnv: threads must be at least 1");
  scenario_ = load_scenario(scenario, set);
  config_.num_worlds = num_worlds;
  config_.num_threads = threads;
  start_engine(seed);
}

void VectorEnv::start_engine(std::uint64_t seed) {
  EnvConfig config = config_;
  config.seed = seed;
  std::shared_ptr<Engine> engine;
  {
    // compiling the scenario and resetting every world touches no Python object
    py::gil_scoped_release release;
    engine = std::make_shared<Engine>(scenario_, config);
  }
  engine_ = std::move(engine);
  config_ = config;
  pristine_ = true;
  // one owner for every view of this engine: the views keep it alive, whatever happens to us
  py::capsule owner(new std::shared_ptr<Engine>(engine_),
                    [](void* p) { delete static_cast<std::shared_ptr<Engine>*>(p); });
  const BatchEnv& env = engine_->env;
  const py::ssize_t n = env.num_worlds(), d = env.obs_dim();
  obs_ = readonly_view(env.observations(), {n, d}, owner);
  final_obs_ = readonly_view(env.final_observations(), {n, d}, owner);
  reward_ = readonly_view(env.rewards(), {n}, owner);
  terminated_ = readonly_bool_view(env.terminated(), n, owner);
  truncated_ = readonly_bool_view(env.truncated(), n, owner);
  ended_ = readonly_bool_view(engine_->ended.data(), n, owner);
  episodes_ = readonly_struct_view(env.episode_records(), n, episode_dtype(), owner);
  invalid_actions_ = readonly_view(env.state().world_invalid_actions.data(), {n}, owner);
}

void VectorEnv::check_open() const {
  if (closed_) throw std::runtime_error("usv.VectorEnv: the env is closed");
}

py::tuple VectorEnv::reset(std::optional<std::uint64_t> seed) {
  check_open();
  BusyGuard guard(busy_);
  if (seed && !(pristine_ && *seed == config_.seed)) start_engine(*seed);
  {
    py::gil_scoped_release release;
    engine_->env.reset();
    std::fill(engine_->ended.begin(), engine_->ended.end(), 0);
  }
  pristine_ = false;
  return py::make_tuple(obs_, py::dict());
}

py::array_t<float, py::array::c_style | py::array::forcecast> VectorEnv::checked_actions(
    const py::object& actions) const {
  using Actions = py::array_t<float, py::array::c_style | py::array::forcecast>;
  Actions a = Actions::ensure(actions);
  if (!a) {
    throw py::type_error("usv.VectorEnv.step: actions must be an array of numbers, got " +
                         py::str(py::type::of(actions)).cast<std::string>());
  }
  if (a.ndim() != 2 || a.shape(0) != config_.num_worlds || a.shape(1) != kActionDim) {
    throw py::value_error("usv.VectorEnv.step: actions must have shape (" +
                          std::to_string(config_.num_worlds) + ", 2) (push, turn per world), got " +
                          shape_string(a));
  }
  return a;
}

py::dict VectorEnv::step_info() const {
  py::dict info;
  info["final_obs"] = final_obs_;
  info["_final_obs"] = ended_;
  info["episode"] = episodes_;
  info["_episode"] = ended_;
  return info;
}

py::tuple VectorEnv::step(const py::object& actions) {
  check_open();
  const auto a = checked_actions(actions);
  BusyGuard guard(busy_);
  {
    py::gil_scoped_release release;
    engine_->env.step(a.data());
    mark_ended(*engine_);
  }
  pristine_ = false;
  return py::make_tuple(obs_, reward_, terminated_, truncated_, step_info());
}

std::pair<double, long long> VectorEnv::step_loop(const py::object& action_sets, long long steps) {
  check_open();
  using Actions = py::array_t<float, py::array::c_style | py::array::forcecast>;
  const Actions a = Actions::ensure(action_sets);
  if (!a || a.ndim() != 3 || a.shape(0) < 1 || a.shape(1) != config_.num_worlds ||
      a.shape(2) != kActionDim) {
    throw py::value_error("step_loop: action_sets must have shape (k, " +
                          std::to_string(config_.num_worlds) + ", 2)");
  }
  BusyGuard guard(busy_);
  const std::size_t set_size = static_cast<std::size_t>(config_.num_worlds) * kActionDim;
  long long episodes = 0;
  double seconds = 0;
  {
    py::gil_scoped_release release;
    BatchEnv& env = engine_->env;
    const auto start = std::chrono::steady_clock::now();
    for (long long s = 0; s < steps; ++s) {
      env.step(a.data() + static_cast<std::size_t>(s % a.shape(0)) * set_size);
      for (int w = 0; w < config_.num_worlds; ++w) {
        episodes += env.terminated()[w] | env.truncated()[w];
      }
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    mark_ended(*engine_);
  }
  pristine_ = false;
  return {seconds, episodes};
}

std::uint64_t VectorEnv::state_hash() const { return hash_state(engine_->env.state()); }

}  // namespace usv::python

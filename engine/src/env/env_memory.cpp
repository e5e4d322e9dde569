// The memory a batch of worlds takes, estimated before it is allocated
// (docs/reliability.md#sizes-the-machine-cannot-hold). Coupled to make_state (state.cpp),
// BatchEnv::Impl::allocate and compile_world_variants (compile_env.cpp): what they allocate per
// world is counted here.
#include "env/env_impl.hpp"

#include "usv/memory.hpp"

#include <cstdint>
#include <string>

namespace usv {

std::uint64_t state_world_bytes() {
  std::uint64_t bytes = sizeof(std::uint32_t);  // world_key
#define USV_STATE_FIELD_BYTES(name, type, width) bytes += sizeof(type) * (width);
  USV_DYNAMICS_FIELDS(USV_STATE_FIELD_BYTES)
#undef USV_STATE_FIELD_BYTES
  return bytes;
}

std::uint64_t world_bytes(const EnvModel& env, const ScenarioSpec& scenario) {
  const EnvDims& dims = env.dims;
  // the two field tables, so that a field added to either is counted
  std::uint64_t bytes = state_world_bytes();
#define USV_ENV_FIELD_BYTES(name, type, width) \
  bytes += sizeof(type) * static_cast<std::uint64_t>(width);
  USV_ENV_FIELDS(USV_ENV_FIELD_BYTES)
#undef USV_ENV_FIELD_BYTES
  bytes += 2 * sizeof(EpisodeRecord);  // records, running
  bytes += 2 * sizeof(float);          // the caller's action row (push, turn)
  if (env.scene) {
    bytes += kNearCapacity * sizeof(detail::SceneListing) + sizeof(std::int32_t) + 2 * sizeof(Real);
    // detail::ChartDraws: each world's [uncharted_random] set, and the copy of its RNG key
    const std::uint64_t drawn = static_cast<std::uint64_t>(
        scenario.chart ? detail::uncharted_capacity(*scenario.chart) : 0);
    bytes += drawn * (sizeof(detail::ObstacleShape) + 3 * sizeof(Real) + sizeof(std::int8_t)) +
             2 * sizeof(std::int32_t) + sizeof(std::uint32_t);
  }
  if (dims.pilot_lanes > 0) {
    // a boat's State per lane, its action, and an entry's rows and actions (an entry has at
    // most all the lanes)
    const std::uint64_t lanes = static_cast<std::uint64_t>(dims.pilot_lanes);
    bytes += lanes * (state_world_bytes() + 2 * sizeof(float));
    bytes += lanes * (static_cast<std::uint64_t>(dims.obs_dim) + 2) * sizeof(float);
  }
  return bytes;
}

std::uint64_t require_world_memory(const EnvModel& env, const ScenarioSpec& scenario,
                                   int num_worlds, const std::string& what) {
  return require_memory(MemoryRequest{what + " " + std::to_string(num_worlds),
                                      static_cast<std::uint64_t>(num_worlds),
                                      world_bytes(env, scenario), 0, "worlds of " + scenario.name});
}

std::uint64_t env_world_bytes(const ScenarioSpec& scenario, const EnvConfig& config) {
  return world_bytes(compile_env(scenario, config), scenario);
}

std::uint64_t require_env_memory(const ScenarioSpec& scenario, const EnvConfig& config,
                                 const std::string& what) {
  return require_world_memory(compile_env(scenario, config), scenario, config.num_worlds, what);
}

}  // namespace usv

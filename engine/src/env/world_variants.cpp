// The per-world variants of EnvConfig (RNG keys, sea states, lidar noise, missions, delays,
// vessel spreads), checked and compiled into the env (docs/environment.md).
#include "env/env_impl.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace usv {
namespace {

template <class T>
void check_per_world(const std::vector<T>& values, int worlds, const char* field) {
  if (!values.empty() && static_cast<int>(values.size()) != worlds) {
    throw InputError(std::string("env: ") + field + ": has " + std::to_string(values.size()) +
                     " entries for " + std::to_string(worlds) + " worlds");
  }
}

// Each of `values` -1 (the scenario's) or in [0, max] of `unit`.
void check_per_world_range(const std::vector<double>& values, double max, const char* field,
                           const char* unit) {
  for (std::size_t w = 0; w < values.size(); ++w) {
    const double v = values[w];
    if (!(v == -1 || (v >= 0 && v <= max))) {
      throw InputError(std::string("env: ") + field + ": " + std::to_string(v) + unit +
                       " of world " + std::to_string(w) + " is not in [0, " + std::to_string(max) +
                       "]" + unit + " (or -1: the scenario's)");
    }
  }
}

}  // namespace

void check_world_overrides(const EnvConfig& config) {
  const int n = config.num_worlds;
  check_per_world(config.world_key, n, "world_key");
  check_per_world(config.world_wave_level, n, "world_wave_level");
  check_per_world(config.world_noise_variance, n, "world_noise_variance");
  check_per_world(config.world_traffic_limit, n, "world_traffic_limit");
  check_per_world(config.world_observation_delay, n, "world_observation_delay");
  check_per_world(config.world_vessel_spread, n, "world_vessel_spread");
  check_per_world_range(config.world_observation_delay, kMaxObservationDelay,
                        "world_observation_delay", " s");
  check_per_world_range(config.world_vessel_spread, kMaxVesselSpread, "world_vessel_spread", "");
  for (std::size_t w = 0; w < config.world_traffic_limit.size(); ++w) {
    if (config.world_traffic_limit[w] < -1) {
      throw InputError(
          "env: world_traffic_limit: " + std::to_string(config.world_traffic_limit[w]) +
          " of world " + std::to_string(w) + " is not a vessel count (or -1: all)");
    }
  }
}

namespace {

// Where the generator draws a quantity, a world may only keep the scenario's own.
void refuse_drawn_overrides(const EnvConfig& config, const GeneratorSpec* generator,
                            double own_noise) {
  if (generator != nullptr && generator->wave_level &&
      std::any_of(config.world_wave_level.begin(), config.world_wave_level.end(),
                  [](int level) { return level != -1; })) {
    throw InputError("env: world_wave_level: the scenario's generator draws each world's level");
  }
  if (generator != nullptr && generator->noise_variance &&
      std::any_of(config.world_noise_variance.begin(), config.world_noise_variance.end(),
                  [own_noise](double v) { return v != own_noise; })) {
    throw InputError(
        "env: world_noise_variance: the scenario's generator draws each world's lidar noise");
  }
}

// A compiled Model per sea state the worlds may meet: the scenario's, the generator's levels and
// the worlds' own; `world_sea` indexes them.
void compile_seas(const ScenarioSpec& scenario, const EnvConfig& config,
                  const GeneratorSpec* generator, EnvModel& env,
                  AlignedVector<std::uint8_t>& world_sea) {
  env.sea_models.assign(1, env.model);
  std::fill(world_sea.begin(), world_sea.end(), std::uint8_t{0});
  int* sea_of_level = env.sea_of_level;
  const auto add_sea = [&](int level) {
    if (sea_of_level[level] >= 0) return;
    WaterSpec water = scenario.water;
    water.waves = wave_level(level);
    water.waves.direction = scenario.water.waves.direction;
    sea_of_level[level] = static_cast<int>(env.sea_models.size());
    env.sea_models.push_back(compile_model(scenario.vessel, water, scenario.step));
    env.model.num_wave_components =
        std::max(env.model.num_wave_components, env.sea_models.back().num_wave_components);
  };
  if (generator != nullptr && generator->wave_level) {
    for (int level = generator->wave_level->min; level <= generator->wave_level->max; ++level) {
      add_sea(level);
    }
  }
  for (std::size_t w = 0; w < config.world_wave_level.size(); ++w) {
    const int level = config.world_wave_level[w];
    if (level == -1) continue;
    if (level < 0 || level > 3) {
      throw InputError("env: world_wave_level: " + std::to_string(level) + " of world " +
                       std::to_string(w) + " is not a wave level 0..3 (or -1)");
    }
    add_sea(level);
    world_sea[w] = static_cast<std::uint8_t>(sea_of_level[level]);
  }
}

void check_world_missions(const EnvConfig& config, int n) {
  check_per_world(config.world_mission, n, "world_mission");
  for (std::size_t w = 0; w < config.world_mission.size(); ++w) {
    const WorldMission& g = config.world_mission[w];
    if (!std::isfinite(g.start_x) || !std::isfinite(g.start_y) || !std::isfinite(g.start_heading) ||
        !std::isfinite(g.goal_x) || !std::isfinite(g.goal_y)) {
      throw InputError("env: world_mission: world " + std::to_string(w) +
                       " has a non-finite start or goal");
    }
  }
}

// Every world's lidar noise: the scenario's, or its own variance.
void compile_noise(const EnvConfig& config, Real sigma, AlignedVector<Real>& world_noise_sigma) {
  std::fill(world_noise_sigma.begin(), world_noise_sigma.end(), sigma);
  for (std::size_t w = 0; w < config.world_noise_variance.size(); ++w) {
    const double variance = config.world_noise_variance[w];
    if (!std::isfinite(variance) || variance < 0 || variance > 100.0) {
      throw InputError("env: world_noise_variance: " + std::to_string(variance) + " of world " +
                       std::to_string(w) + " is not a variance in [0, 100] m^2");
    }
    world_noise_sigma[w] = static_cast<Real>(std::sqrt(variance));
  }
}

}  // namespace

// The per-world overrides of EnvConfig: RNG keys, sea states (one compiled Model per distinct
// wave level) and lidar noise. The stepping model keeps the scenario's constants and iterates
// the wave lanes of the largest sea; a smaller sea's unused lanes hold zero amplitude.
void BatchEnv::Impl::compile_world_variants() {
  const int n = config.num_worlds;
  for (int w = 0; w < n; ++w) {
    state.world_key[w] = config.world_key.empty()
                             ? config.first_world + static_cast<std::uint32_t>(w)
                             : config.world_key[w];
  }
  const GeneratorSpec* generator = env.generator ? &env.generator->spec : nullptr;
  refuse_drawn_overrides(config, generator, scenario.lidar.noise_variance);
  compile_seas(scenario, config, generator, env, world_sea);
  check_world_missions(config, n);
  if (env.scene) {
    env.chart_draws = detail::draw_chart_worlds(
        *scenario.chart, config.seed,
        std::vector<std::uint32_t>(state.world_key.begin(), state.world_key.end()));
  }
  compile_noise(config, env.lidar.noise_sigma, world_noise_sigma);
}

}  // namespace usv

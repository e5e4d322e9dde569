// Batch state allocation, episode resets (waves drawn by dynamics/wave_field.cpp), and state
// hashing.
#include "usv/state.hpp"

#include "dynamics/actuators.hpp"
#include "dynamics/wave_field.hpp"

#include "usv/assert.hpp"
#include "usv/fnv.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace usv {

// Its bytes per world are counted by state_world_bytes (env/env_memory.cpp).
State make_state(int num_worlds, std::uint64_t seed) {
  USV_ASSERT(num_worlds >= 0, "make_state: negative world count");
  State s;
  s.num_worlds = num_worlds;
  s.seed = seed;
  const auto n = static_cast<std::size_t>(num_worlds);
#define USV_ALLOCATE_FIELD(name, type, width) s.name.assign(n*(width), type{});
  USV_DYNAMICS_FIELDS(USV_ALLOCATE_FIELD)
#undef USV_ALLOCATE_FIELD
  s.world_key.resize(n);
  for (std::size_t w = 0; w < n; ++w) s.world_key[w] = static_cast<std::uint32_t>(w);
  // every world the model as compiled until a start says otherwise
  for (auto* scale : {&s.vessel_thrust_scale, &s.vessel_damping_scale, &s.vessel_mass_scale,
                      &s.vessel_nozzle_scale, &s.vessel_lag_scale}) {
    std::fill(scale->begin(), scale->end(), Real(1));
  }
  return s;
}

namespace {

// The episode counter, the clock, the pose and velocity, and actuators settled on the command.
void begin_motion(const Model& model, State& state, int w, const WorldStart& start) {
  USV_ASSERT(w >= 0 && w < state.num_worlds, "reset_world: world index out of range");
  USV_ASSERT(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.psi) &&
                 std::isfinite(start.u) && std::isfinite(start.v) && std::isfinite(start.r) &&
                 std::isfinite(start.push) && std::isfinite(start.turn) &&
                 std::isfinite(start.current_x) && std::isfinite(start.current_y) &&
                 std::isfinite(start.wind_x) && std::isfinite(start.wind_y),
             "reset_world: non-finite start");
  USV_ASSERT(start.thrust_scale > 0 && start.damping_scale > 0 && start.mass_scale > 0 &&
                 start.nozzle_scale > 0 && start.lag_scale > 0,
             "reset_world: vessel scales must be positive");
  state.world_episode[w] += 1;
  state.world_time[w] = 0;
  state.hull_x[w] = start.x;
  state.hull_y[w] = start.y;
  state.hull_psi[w] = start.psi;
  state.hull_u[w] = start.u;
  state.hull_v[w] = start.v;
  state.hull_r[w] = start.r;
  state.command_push[w] = start.push;
  state.command_turn[w] = start.turn;
  state.vessel_thrust_scale[w] = start.thrust_scale;
  state.vessel_damping_scale[w] = start.damping_scale;
  state.vessel_mass_scale[w] = start.mass_scale;
  state.vessel_nozzle_scale[w] = start.nozzle_scale;
  state.vessel_lag_scale[w] = start.lag_scale;
  const JetCommand<Real> jets = jet_command<Real>(model, start.push, start.turn);
  state.jet_thrust_port[w] = jets.thrust_port;
  state.jet_thrust_starboard[w] = jets.thrust_starboard;
  state.jet_nozzle_angle[w] = jets.nozzle_angle * start.nozzle_scale;
}

}  // namespace

void reset_world(const Model& model, State& state, int w, const WorldStart& start) {
  begin_motion(model, state, w, start);
  state.water_current_x[w] = start.own_water ? start.current_x : model.current_x;
  state.water_current_y[w] = start.own_water ? start.current_y : model.current_y;
  state.air_wind_x[w] = start.own_water ? start.wind_x : model.wind_x;
  state.air_wind_y[w] = start.own_water ? start.wind_y : model.wind_y;
  detail::sample_waves(model, state, w,
                       start.own_water ? start.wave_direction : model.water.waves.direction);
}

void reset_companion(const Model& model, State& state, int a, const WorldStart& start,
                     const State& world, int w) {
  begin_motion(model, state, a, start);
  const auto copy = [&](auto& to, const auto& from, std::size_t width) {
    std::copy_n(from.data() + w * width, width, to.data() + a * width);
  };
  copy(state.wave_omega, world.wave_omega, kMaxWaveComponents);
  copy(state.wave_number, world.wave_number, kMaxWaveComponents);
  copy(state.wave_dir_cos, world.wave_dir_cos, kMaxWaveComponents);
  copy(state.wave_dir_sin, world.wave_dir_sin, kMaxWaveComponents);
  copy(state.wave_phase, world.wave_phase, kMaxWaveComponents);
  copy(state.wave_force, world.wave_force, kMaxWaveComponents);
  copy(state.wave_orbital, world.wave_orbital, kMaxWaveComponents);
  copy(state.wave_stokes_x, world.wave_stokes_x, 1);
  copy(state.wave_stokes_y, world.wave_stokes_y, 1);
  copy(state.water_current_x, world.water_current_x, 1);
  copy(state.water_current_y, world.water_current_y, 1);
  copy(state.air_wind_x, world.air_wind_x, 1);
  copy(state.air_wind_y, world.air_wind_y, 1);
}

std::uint64_t hash_state(const State& state) {
  std::uint64_t h = kFnvOffset;
  const std::int64_t worlds = state.num_worlds;
  fnv1a_add(h, &worlds, sizeof worlds);
#define USV_HASH_FIELD(name, type, width) \
  fnv1a_add(h, state.name.data(), state.name.size() * sizeof(type));
  USV_DYNAMICS_FIELDS(USV_HASH_FIELD)
#undef USV_HASH_FIELD
  return h;
}

std::uint64_t hash_world(const State& state, int w) {
  USV_ASSERT(w >= 0 && w < state.num_worlds, "hash_world: world index out of range");
  std::uint64_t h = kFnvOffset;
#define USV_HASH_WORLD_FIELD(name, type, width) \
  fnv1a_add(h, state.name.data() + static_cast<std::size_t>(w) * (width), (width) * sizeof(type));
  USV_DYNAMICS_FIELDS(USV_HASH_WORLD_FIELD)
#undef USV_HASH_WORLD_FIELD
  return h;
}

}  // namespace usv

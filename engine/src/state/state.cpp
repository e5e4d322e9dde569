// Batch state allocation, episode resets (waves drawn by dynamics/wave_field.cpp), and state
// hashing.
#include "usv/state.hpp"

#include "dynamics/actuators.hpp"
#include "dynamics/wave_field.hpp"
#include "util/fnv.hpp"

#include "usv/assert.hpp"

#include <cmath>
#include <cstring>

namespace usv {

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
  return s;
}

void reset_world(const Model& model, State& state, int w, const WorldStart& start) {
  USV_ASSERT(w >= 0 && w < state.num_worlds, "reset_world: world index out of range");
  USV_ASSERT(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.psi) &&
                 std::isfinite(start.u) && std::isfinite(start.v) && std::isfinite(start.r) &&
                 std::isfinite(start.push) && std::isfinite(start.turn) &&
                 std::isfinite(start.current_x) && std::isfinite(start.current_y) &&
                 std::isfinite(start.wind_x) && std::isfinite(start.wind_y),
             "reset_world: non-finite start");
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
  const JetCommand<Real> jets = jet_command<Real>(model, start.push, start.turn);
  state.jet_thrust_port[w] = jets.thrust_port;
  state.jet_thrust_starboard[w] = jets.thrust_starboard;
  state.jet_nozzle_angle[w] = jets.nozzle_angle;
  state.water_current_x[w] = start.own_water ? start.current_x : model.current_x;
  state.water_current_y[w] = start.own_water ? start.current_y : model.current_y;
  state.air_wind_x[w] = start.own_water ? start.wind_x : model.wind_x;
  state.air_wind_y[w] = start.own_water ? start.wind_y : model.wind_y;
  detail::sample_waves(model, state, w,
                       start.own_water ? start.wave_direction : model.water.waves.direction);
}

using detail::fnv1a;
using detail::kFnvOffset;

std::uint64_t hash_state(const State& state) {
  std::uint64_t h = kFnvOffset;
  const std::int64_t worlds = state.num_worlds;
  fnv1a(h, &worlds, sizeof worlds);
#define USV_HASH_FIELD(name, type, width) \
  fnv1a(h, state.name.data(), state.name.size() * sizeof(type));
  USV_DYNAMICS_FIELDS(USV_HASH_FIELD)
#undef USV_HASH_FIELD
  return h;
}

std::uint64_t hash_world(const State& state, int w) {
  USV_ASSERT(w >= 0 && w < state.num_worlds, "hash_world: world index out of range");
  std::uint64_t h = kFnvOffset;
#define USV_HASH_WORLD_FIELD(name, type, width) \
  fnv1a(h, state.name.data() + static_cast<std::size_t>(w) * (width), (width) * sizeof(type));
  USV_DYNAMICS_FIELDS(USV_HASH_WORLD_FIELD)
#undef USV_HASH_WORLD_FIELD
  return h;
}

}  // namespace usv

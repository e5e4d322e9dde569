#pragma once
// A block of kLanes worlds copied out of the State for the duration of one action step, so that
// every physics operation acts on all of them at once. Lanes past the last world repeat the
// block's first world and are never stored back.

#include "dynamics/actuators.hpp"

#include "usv/fast_math.hpp"
#include "usv/model.hpp"
#include "usv/state.hpp"

#include <type_traits>

namespace usv::detail {

// X(block member, State field)
// clang-format off
#define USV_LANE_FIELDS(X)                        \
  X(x, hull_x)                                    \
  X(y, hull_y)                                    \
  X(psi, hull_psi)                                \
  X(u, hull_u)                                    \
  X(v, hull_v)                                    \
  X(r, hull_r)                                    \
  X(thrust_port, jet_thrust_port)                 \
  X(thrust_starboard, jet_thrust_starboard)       \
  X(nozzle, jet_nozzle_angle)                     \
  X(push, command_push)                           \
  X(turn, command_turn)                           \
  X(time, world_time)                             \
  X(stokes_x, wave_stokes_x)                      \
  X(stokes_y, wave_stokes_y)                      \
  X(current_x, water_current_x)                   \
  X(current_y, water_current_y)                   \
  X(wind_x, air_wind_x)                           \
  X(wind_y, air_wind_y)                           \
  X(thrust_scale, vessel_thrust_scale)            \
  X(damping_scale, vessel_damping_scale)          \
  X(mass_scale, vessel_mass_scale)                \
  X(nozzle_scale, vessel_nozzle_scale)            \
  X(lag_scale, vessel_lag_scale)

#define USV_LANE_WAVE_FIELDS(X)                   \
  X(wave_omega)                                   \
  X(wave_number)                                  \
  X(wave_dir_cos)                                 \
  X(wave_dir_sin)                                 \
  X(wave_phase)                                   \
  X(wave_force)                                   \
  X(wave_orbital)
// clang-format on

// The lane table is a second list of the State's per-world Real fields, so the compiler checks
// it against the State table: every Real field of the State is a lane (a field left out would
// never be stepped), and nothing else is.
namespace lane_check {
struct StateField {
  const char* name;
  bool real;
};
constexpr StateField kStateFields[] = {
#define USV_STATE_FIELD(name, type, width) {#name, std::is_same_v<type, Real>},
    USV_DYNAMICS_FIELDS(USV_STATE_FIELD)
#undef USV_STATE_FIELD
};
constexpr const char* kLaneFields[] = {
#define USV_LANE_NAME(member, field) #field,
    USV_LANE_FIELDS(USV_LANE_NAME)
#undef USV_LANE_NAME
#define USV_WAVE_LANE_NAME(field) #field,
        USV_LANE_WAVE_FIELDS(USV_WAVE_LANE_NAME)
#undef USV_WAVE_LANE_NAME
};
constexpr bool same(const char* a, const char* b) {
  while (*a != 0 && *a == *b) ++a, ++b;
  return *a == *b;
}
constexpr bool is_lane(const char* name) {
  for (const char* lane : kLaneFields) {
    if (same(lane, name)) return true;
  }
  return false;
}
constexpr bool lanes_match_state() {
  int reals = 0;
  for (const StateField& f : kStateFields) {
    if (f.real != is_lane(f.name)) return false;
    reals += f.real ? 1 : 0;
  }
  return reals == static_cast<int>(sizeof(kLaneFields) / sizeof(kLaneFields[0]));
}
static_assert(lanes_match_state(),
              "USV_LANE_FIELDS and USV_LANE_WAVE_FIELDS must list every Real field of "
              "USV_DYNAMICS_FIELDS (usv/state.hpp) once, and nothing else");
}  // namespace lane_check

struct LaneBlock {
  int first = 0;  // first world of the block
  int count = 0;  // worlds in the block, 1..kLanes
#define USV_DECLARE_LANE(member, field) Lanes member;
  USV_LANE_FIELDS(USV_DECLARE_LANE)
#undef USV_DECLARE_LANE
#define USV_DECLARE_WAVE_LANE(field) Lanes field[kMaxWaveComponents];
  USV_LANE_WAVE_FIELDS(USV_DECLARE_WAVE_LANE)
#undef USV_DECLARE_WAVE_LANE
  Lanes rise_blend, fall_blend;  // [-] the jets' lags per physics step (usv/model.hpp)
};

/// The jets' lags of each lane's vessel: the model's, or recomputed where the episode scales
/// its time constants (once per load, not per physics step).
inline void load_jet_lags(const Model& model, LaneBlock& block) {
  for (int l = 0; l < kLanes; ++l) {
    const Real scale = block.lag_scale[l];
    if (scale == Real(1)) {
      block.rise_blend[l] = model.actuator_blend;
      block.fall_blend[l] = model.thrust_fall_blend;
      continue;
    }
    const double dt = model.step.physics_dt;
    block.rise_blend[l] = lag_blend(dt, double(model.jet_time_constant) * scale);
    block.fall_blend[l] = model.jet_spin_down_time_constant > 0
                              ? lag_blend(dt, double(model.jet_spin_down_time_constant) * scale)
                              : block.rise_blend[l];
  }
}

/// Copies worlds [first, first + count) into `block`; wave components are transposed from
/// (world x component) to (component x lane).
inline void load_block(const Model& model, const State& state, int first, int count,
                       LaneBlock& block) {
  block.first = first;
  block.count = count;
  for (int l = 0; l < kLanes; ++l) {
    const int w = first + (l < count ? l : 0);
#define USV_LOAD_LANE(member, field) block.member[l] = state.field[w];
    USV_LANE_FIELDS(USV_LOAD_LANE)
#undef USV_LOAD_LANE
    for (int i = 0; i < model.num_wave_components; ++i) {
      const int index = w * kMaxWaveComponents + i;
#define USV_LOAD_WAVE_LANE(field) block.field[i][l] = state.field[index];
      USV_LANE_WAVE_FIELDS(USV_LOAD_WAVE_LANE)
#undef USV_LOAD_WAVE_LANE
    }
  }
  load_jet_lags(model, block);
}

/// Writes the block's kinematic and actuator lanes back (waves are constant within an episode).
inline void store_block(const LaneBlock& block, State& state) {
  for (int l = 0; l < block.count; ++l) {
    const int w = block.first + l;
#define USV_STORE_LANE(member, field) state.field[w] = block.member[l];
    USV_LANE_FIELDS(USV_STORE_LANE)
#undef USV_STORE_LANE
  }
}

/// One physics step of model.dt for every lane of the block.
void substep_block(const Model& model, LaneBlock& block);

}  // namespace usv::detail

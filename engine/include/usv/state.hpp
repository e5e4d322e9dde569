#pragma once
/// @file state.hpp
/// Mutable batch state: structure of arrays, world index first. One field table
/// (USV_DYNAMICS_FIELDS) drives allocation and hashing.

#include "usv/model.hpp"
#include "usv/real.hpp"

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace usv {

/// 64-byte aligned allocator, so that per-world lanes start on a cache line.
template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  constexpr AlignedAllocator(const AlignedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new[](n * sizeof(T), std::align_val_t{64}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete[](p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

// X(name, type, width, unit/meaning). width is elements per world.
#define USV_DYNAMICS_FIELDS(X)                                                             \
  X(hull_x, Real, 1)                         /* [m] world position, east */                \
  X(hull_y, Real, 1)                         /* [m] world position, north */               \
  X(hull_psi, Real, 1)                       /* [rad] heading, CCW from +x */              \
  X(hull_u, Real, 1)                         /* [m/s] surge, over ground */                \
  X(hull_v, Real, 1)                         /* [m/s] sway (to port), over ground */       \
  X(hull_r, Real, 1)                         /* [rad/s] yaw rate, CCW */                   \
  X(jet_thrust_port, Real, 1)                /* [N] lagged thrust, port jet */             \
  X(jet_thrust_starboard, Real, 1)           /* [N] lagged thrust, starboard jet */        \
  X(jet_nozzle_angle, Real, 1)               /* [rad] lagged nozzle angle */               \
  X(command_push, Real, 1)                   /* [-] last valid push in [0, 1] */           \
  X(command_turn, Real, 1)                   /* [-] last valid turn in [-1, 1] */          \
  X(world_time, Real, 1)                     /* [s] since the episode began */             \
  X(world_episode, std::uint32_t, 1)         /* [-] episodes begun in this world */        \
  X(world_invalid_actions, std::uint32_t, 1) /* [-] NaN/inf actions refused */             \
  X(wave_omega, Real, kMaxWaveComponents)    /* [rad/s] component frequency */             \
  X(wave_number, Real, kMaxWaveComponents)   /* [rad/m] k = omega^2 / g */                 \
  X(wave_dir_cos, Real, kMaxWaveComponents)  /* [-] cos of travel direction */             \
  X(wave_dir_sin, Real, kMaxWaveComponents)  /* [-] sin of travel direction */             \
  X(wave_phase, Real, kMaxWaveComponents)    /* [rad] random phase */                      \
  X(wave_force, Real, kMaxWaveComponents)    /* [N/m^2] rho g a (1 - e^-kT) / k */         \
  X(wave_orbital, Real, kMaxWaveComponents)  /* [m/s] omega a e^(-kT/2) */                 \
  X(wave_stokes_x, Real, 1)                  /* [m/s] Stokes drift at z = -T/2 */          \
  X(wave_stokes_y, Real, 1)                  /* [m/s] */                                   \
  X(water_current_x, Real, 1)                /* [m/s] uniform current, world frame */      \
  X(water_current_y, Real, 1)                /* [m/s] */                                   \
  X(air_wind_x, Real, 1)                     /* [m/s] mean wind, world frame */            \
  X(air_wind_y, Real, 1)                     /* [m/s] */                                   \
  X(vessel_thrust_scale, Real, 1)            /* [-] this episode's jet thrust / model's */ \
  X(vessel_damping_scale, Real, 1)           /* [-] hull damping / the model's */          \
  X(vessel_mass_scale, Real, 1)              /* [-] mass, added mass, inertia / model's */ \
  X(vessel_nozzle_scale, Real, 1)            /* [-] nozzle deflection / the model's */     \
  X(vessel_lag_scale, Real, 1)               /* [-] jets' time constants / the model's */

/// The batch state of `num_worlds` vessels. Allocated once by make_state; no step allocates.
struct State {
  int num_worlds = 0;
  std::uint64_t seed = 0;
  std::vector<std::uint32_t>
      world_key;  // [num_worlds] RNG key of each world (EnvConfig), w by default
#define USV_DECLARE_FIELD(name, type, width) AlignedVector<type> name;
  USV_DYNAMICS_FIELDS(USV_DECLARE_FIELD)
#undef USV_DECLARE_FIELD
};

/// Allocates every field for `num_worlds` worlds, zeroed; `seed` keys the world RNGs.
State make_state(int num_worlds, std::uint64_t seed);

/// Initial conditions of one world at an episode start.
struct WorldStart {
  Real x = 0, y = 0, psi = 0;  // [m], [m], [rad]
  Real u = 0, v = 0, r = 0;    // [m/s], [m/s], [rad/s]
  Real push = 0, turn = 0;     // command held from the start; actuators start settled on it
  /// The world's own water in place of the model's current, wind and mean wave direction
  /// (scenario generators draw them per episode).
  bool own_water = false;
  Real current_x = 0, current_y = 0;  // [m/s] world frame
  Real wind_x = 0, wind_y = 0;        // [m/s]
  double wave_direction = 0;          // [rad] mean direction the waves travel toward
  /// The world's vessel as a perturbation of the model's (usv/scenario.hpp
  /// VesselVariationSpec): factors on the jet thrust, the hull damping, the mass and inertia,
  /// the nozzle deflection and the jets' time constants; 1 is the model as compiled.
  Real thrust_scale = 1, damping_scale = 1, mass_scale = 1, nozzle_scale = 1, lag_scale = 1;
};

/// Begins a new episode in world w: increments its episode counter, samples its wave field from
/// the counter-based RNG keyed by (seed, w, episode), and sets the start pose, velocity, settled
/// actuators and the world's current and wind (the model's unless start.own_water). A world
/// never reset has no current and no wind.
void reset_world(const Model& model, State& state, int w, const WorldStart& start);

/// Begins a new episode of lane `a` of `state` as a second boat in world w of `world` (a policy
/// traffic vessel, usv/traffic_pilot.hpp): start pose, velocity and settled actuators as
/// reset_world sets them, and world w's waves, current and wind, so that both boats are in the
/// same sea. Call after world w's own reset_world.
void reset_companion(const Model& model, State& state, int a, const WorldStart& start,
                     const State& world, int w);

/// FNV-1a hash over every field of every world, in field-table order (determinism tests).
std::uint64_t hash_state(const State& state);

/// FNV-1a hash over every field of world w alone: equal for the same world whatever the batch
/// size or thread count that stepped it.
std::uint64_t hash_world(const State& state, int w);

}  // namespace usv

// Batch state allocation, episode resets with keyed wave sampling, and state hashing.
#include "usv/state.hpp"

#include "dynamics/actuators.hpp"

#include "usv/assert.hpp"
#include "usv/rng.hpp"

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

namespace {

// Direction offset from the mean drawn from D ~ cos^(2s) on (-pi/2, pi/2) by rejection; a
// bounded number of tries keeps the draw count finite (the tail after 64 rejections has
// probability < 1e-12 for s <= 50 ... and falls back to the mean direction).
double sample_spreading(Rng& rng, double s) {
  if (s <= 0.0) return rng.uniform(-0.5 * kPi, 0.5 * kPi);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const double mu = rng.uniform(-0.5 * kPi, 0.5 * kPi);
    if (rng.uniform() < std::pow(std::cos(mu), 2.0 * s)) return mu;
  }
  return 0.0;
}

void sample_waves(const Model& model, State& state, int w) {
  const int base = w * kMaxWaveComponents;
  const WaveSpec& spec = model.water.waves;
  Rng rng(state.seed, state.world_key[w], state.world_episode[w], 0, RngStream::kWaves);
  const double draft = model.draft;
  double stokes_x = 0.0, stokes_y = 0.0;
  for (int i = 0; i < kMaxWaveComponents; ++i) {
    double omega = 0, k = 0, amplitude = 0, dir = 0, phase = 0;
    if (i < model.num_wave_components) {
      // single summation: a random frequency inside bin i, a_i = sqrt(2 S(omega_i) domega)
      omega = model.wave_omega_lo + (i + rng.uniform()) * model.wave_domega;
      k = omega * omega / kGravity;
      amplitude = std::sqrt(2.0 * wave_spectral_density(spec, omega) * model.wave_domega);
      dir = spec.direction + sample_spreading(rng, spec.spreading);
      phase = rng.uniform(0.0, 2.0 * kPi);
    }
    state.wave_omega[base + i] = static_cast<Real>(omega);
    state.wave_number[base + i] = static_cast<Real>(k);
    state.wave_dir_cos[base + i] = static_cast<Real>(std::cos(dir));
    state.wave_dir_sin[base + i] = static_cast<Real>(std::sin(dir));
    state.wave_phase[base + i] = static_cast<Real>(phase);
    // Froude-Krylov on a flat-bottomed B x T section: rho g a B (1 - e^-kT) / k per unit
    // length and beam (usv_physics.md 3.4, step 3); the long-wave limit of the bracket is T.
    const double depth_factor = k > 0.0 ? (1.0 - std::exp(-k * draft)) / k : draft;
    state.wave_force[base + i] =
        static_cast<Real>(model.density * kGravity * amplitude * depth_factor);
    // Airy orbital speed at mid-draft, z = -T/2.
    state.wave_orbital[base + i] =
        static_cast<Real>(omega * amplitude * std::exp(-0.5 * k * draft));
    // Stokes drift U_s = sum omega k a^2 e^(2kz) at z = -T/2 (usv_physics.md 3.4).
    const double drift = omega * k * amplitude * amplitude * std::exp(-k * draft);
    stokes_x += drift * std::cos(dir);
    stokes_y += drift * std::sin(dir);
  }
  const bool drift = model.stokes_drift;
  state.wave_stokes_x[w] = drift ? static_cast<Real>(stokes_x) : Real(0);
  state.wave_stokes_y[w] = drift ? static_cast<Real>(stokes_y) : Real(0);
}

}  // namespace

void reset_world(const Model& model, State& state, int w, const WorldStart& start) {
  USV_ASSERT(w >= 0 && w < state.num_worlds, "reset_world: world index out of range");
  USV_ASSERT(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.psi) &&
                 std::isfinite(start.u) && std::isfinite(start.v) && std::isfinite(start.r) &&
                 std::isfinite(start.push) && std::isfinite(start.turn),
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
  sample_waves(model, state, w);
}

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;

void fnv1a(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

}  // namespace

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

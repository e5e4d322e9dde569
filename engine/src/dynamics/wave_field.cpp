// The random wave field of a world, drawn at each episode start from the counter-based RNG keyed
// by (seed, world, episode): single summation over the spectrum's frequency bins
// (docs/physics.md#waves).
#include "dynamics/wave_field.hpp"

#include "usv/rng.hpp"

#include <cmath>

namespace usv::detail {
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

}  // namespace

void sample_waves(const Model& model, State& state, int w, double direction) {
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
      dir = direction + sample_spreading(rng, spec.spreading);
      phase = rng.uniform(0.0, 2.0 * kPi);
    }
    state.wave_omega[base + i] = static_cast<Real>(omega);
    state.wave_number[base + i] = static_cast<Real>(k);
    state.wave_dir_cos[base + i] = static_cast<Real>(std::cos(dir));
    state.wave_dir_sin[base + i] = static_cast<Real>(std::sin(dir));
    state.wave_phase[base + i] = static_cast<Real>(phase);
    // Froude-Krylov on a flat-bottomed B x T section: rho g a B (1 - e^-kT) / k per unit
    // length and beam, the dynamic pressure rho g a e^(kz) integrated over z in [-T, 0]; the
    // long-wave limit of the bracket is T.
    const double depth_factor = k > 0.0 ? (1.0 - std::exp(-k * draft)) / k : draft;
    state.wave_force[base + i] =
        static_cast<Real>(model.density * kGravity * amplitude * depth_factor);
    // Airy orbital speed at mid-draft, z = -T/2.
    state.wave_orbital[base + i] =
        static_cast<Real>(omega * amplitude * std::exp(-0.5 * k * draft));
    // Stokes drift U_s = sum omega k a^2 e^(2kz) at z = -T/2 (Stokes 1847, deep water).
    const double drift = omega * k * amplitude * amplitude * std::exp(-k * draft);
    stokes_x += drift * std::cos(dir);
    stokes_y += drift * std::sin(dir);
  }
  const bool drift = model.stokes_drift;
  state.wave_stokes_x[w] = drift ? static_cast<Real>(stokes_x) : Real(0);
  state.wave_stokes_y[w] = drift ? static_cast<Real>(stokes_y) : Real(0);
}

}  // namespace usv::detail

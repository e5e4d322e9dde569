// Wave spectra (after MSS LIBRARY/environment/waveSpectrum.m; docs/physics.md#wave-field) and the
// wave-level presets (docs/physics.md#wave-levels).
#include "usv/water.hpp"

#include "usv/error.hpp"
#include "usv/model.hpp"
#include "usv/real.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace usv {

WaveSpec wave_level(int level) {
  // The paper's Levels I-III (Fig. 1) rendered for a 1 m, 0.28 m-high boat on a lake: fetch-
  // limited wind seas of steepness Hs / lambda_p ~ 1/45 to 1/30, from ripples to waves nearly
  // as high as the hull. docs/physics.md#wave-levels gives the reasoning and the WMO mapping.
  WaveSpec waves;
  waves.spectrum = WaveSpectrum::kJonswap;
  waves.jonswap_gamma = 3.3;
  waves.spreading = 2.0;
  switch (level) {
    case 0:
      waves.spectrum = WaveSpectrum::kNone;
      waves.significant_height = 0.0;
      break;
    case 1:
      waves.significant_height = 0.05;
      waves.peak_period = 1.2;
      break;
    case 2:
      waves.significant_height = 0.12;
      waves.peak_period = 1.6;
      break;
    case 3:
      waves.significant_height = 0.22;
      waves.peak_period = 2.1;
      break;
    default:
      throw InputError("wave level " + std::to_string(level) + " unknown (0 = calm, 1..3)");
  }
  return waves;
}

int parse_wave_level(const std::string& text) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::toupper(c); });
  if (t == "CALM" || t == "0") return 0;
  if (t == "I" || t == "1") return 1;
  if (t == "II" || t == "2") return 2;
  if (t == "III" || t == "3") return 3;
  throw InputError("wave level '" + text + "': expected calm, I, II or III (or 0..3)");
}

std::string wave_level_name(int level) {
  switch (level) {
    case 0:
      return "calm";
    case 1:
      return "I";
    case 2:
      return "II";
    case 3:
      return "III";
    default:
      return "?";
  }
}

double wave_spectral_density(const WaveSpec& waves, double omega) {
  if (waves.spectrum == WaveSpectrum::kNone || omega <= 0.0) return 0.0;
  const double hs = waves.significant_height;
  const double omega_p = 2.0 * kPi / waves.peak_period;
  // Two-parameter Pierson-Moskowitz (Bretschneider) in (Hs, omega_p).
  const double ratio4 = std::pow(omega_p / omega, 4.0);
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(omega_p, 4.0) * std::pow(omega, -5.0) *
                    std::exp(-1.25 * ratio4);
  if (waves.spectrum == WaveSpectrum::kPiersonMoskowitz) return pm;
  // JONSWAP with the normalisation (1 - 0.287 ln gamma) that keeps Hs (MSS waveSpectrum.m).
  const double sigma = omega <= omega_p ? 0.07 : 0.09;
  const double shape =
      std::exp(-(omega - omega_p) * (omega - omega_p) / (2.0 * sigma * sigma * omega_p * omega_p));
  return (1.0 - 0.287 * std::log(waves.jonswap_gamma)) * pm * std::pow(waves.jonswap_gamma, shape);
}

static double integrate_spectrum(const WaveSpec& waves, double lo, double hi) {
  constexpr int kSamples = 4000;
  const double h = (hi - lo) / kSamples;
  double sum = 0.5 * (wave_spectral_density(waves, lo) + wave_spectral_density(waves, hi));
  for (int i = 1; i < kSamples; ++i) sum += wave_spectral_density(waves, lo + i * h);
  return sum * h;
}

double wave_band_energy_fraction(const WaveSpec& waves) {
  if (waves.spectrum == WaveSpectrum::kNone) return 1.0;
  const double omega_p = 2.0 * kPi / waves.peak_period;
  const double total = integrate_spectrum(waves, 0.05 * omega_p, 20.0 * omega_p);
  const double band = integrate_spectrum(waves, waves.min_frequency_ratio * omega_p,
                                         waves.max_frequency_ratio * omega_p);
  return band / total;
}

}  // namespace usv

namespace usv {

WaveStatistics wave_statistics(const WaveSpec& waves, double depth) {
  WaveStatistics s;
  if (waves.spectrum == WaveSpectrum::kNone) return s;
  s.peak_wavelength = kGravity * waves.peak_period * waves.peak_period / (2.0 * kPi);
  s.steepness = waves.significant_height / s.peak_wavelength;
  s.band_energy_fraction = wave_band_energy_fraction(waves);
  const double omega_p = 2.0 * kPi / waves.peak_period;
  const double lo = 0.05 * omega_p, hi = 20.0 * omega_p;
  constexpr int kSamples = 20000;
  const double h = (hi - lo) / kSamples;
  double velocity_variance = 0, drift = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double omega = lo + (i + 0.5) * h;
    const double k = omega * omega / kGravity;
    const double density = wave_spectral_density(waves, omega) * h;
    velocity_variance += omega * omega * std::exp(-2.0 * k * depth) * density;
    drift += 2.0 * omega * omega * omega / kGravity * std::exp(-2.0 * k * depth) * density;
  }
  s.orbital_speed = 2.0 * std::sqrt(velocity_variance);
  s.stokes_drift = drift;
  return s;
}

}  // namespace usv

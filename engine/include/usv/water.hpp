#pragma once
/// @file water.hpp
/// The water scene of one model: wave spectrum, current, wind. Wave levels I-III are presets
/// documented in docs/physics.md#wave-levels.

#include <string>

namespace usv {

enum class WaveSpectrum { kNone, kPiersonMoskowitz, kJonswap };

/// A short-crested irregular sea by single summation: each component has its own frequency,
/// drawn inside an equal-width bin, and its own direction, drawn from the spreading function,
/// so the record neither repeats nor phase-locks (docs/physics.md#wave-field; MSS
/// waveDirectionalSpectrum.m draws its frequencies the same way).
struct WaveSpec {
  WaveSpectrum spectrum = WaveSpectrum::kNone;
  double significant_height = 0.0;   // [m] Hs
  double peak_period = 1.0;          // [s] Tp
  double direction = 0.0;            // [rad] mean direction the waves travel toward (world)
  double spreading = 2.0;            // [-] s in D(mu) ~ cos^(2s)(mu - mean), |mu - mean| < pi/2
  double jonswap_gamma = 3.3;        // [-] peak enhancement
  int components = 16;               // [-] number of spectral components (<= kMaxWaveComponents)
  double min_frequency_ratio = 0.6;  // [-] lowest component frequency / peak frequency
  double max_frequency_ratio = 2.2;  // [-] highest component frequency / peak frequency
};

/// Water, current and wind of a scene.
struct WaterSpec {
  double density = 1000.0;  // [kg/m^3] fresh water (lake, pool)
  WaveSpec waves;
  double current_speed = 0.0;      // [m/s] uniform current
  double current_direction = 0.0;  // [rad] direction the current flows toward (world)
  double wind_speed = 0.0;         // [m/s] mean wind at 1 m
  double wind_direction = 0.0;     // [rad] direction the wind blows toward (world)
  bool stokes_drift = true;        // add the waves' Stokes drift to the current (3.4)
};

/// Wave level presets: 0 = calm, 1..3 = the paper's Levels I..III scaled to a 1 m boat on a
/// lake (docs/physics.md#wave-levels). Throws InputError for any other level.
WaveSpec wave_level(int level);

/// Parses "calm", "0", "I", "II", "III", "1", "2", "3" (case-insensitive); throws InputError.
int parse_wave_level(const std::string& text);

/// Roman numeral of a level ("calm" for 0).
std::string wave_level_name(int level);

}  // namespace usv

namespace usv {

/// Derived statistics of a sea state (for the level table in docs/physics.md).
struct WaveStatistics {
  double peak_wavelength = 0;       // [m] deep water, g Tp^2 / (2 pi)
  double steepness = 0;             // [-] Hs / peak_wavelength
  double band_energy_fraction = 0;  // [-] variance inside the model's frequency band
  double orbital_speed = 0;         // [m/s] significant orbital speed at depth, 2 sqrt(m2(z))
  double stokes_drift = 0;          // [m/s] Stokes drift at depth, 2 int omega^3 S e^(2kz) / g
};

/// Statistics of `waves` at depth `depth` [m] below the surface (>= 0).
WaveStatistics wave_statistics(const WaveSpec& waves, double depth);

}  // namespace usv

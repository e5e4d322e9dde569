// Tests engine/src/model/water.cpp: spectra, wave-level presets and their parsing.
#include "usv/water.hpp"

#include "usv/error.hpp"
#include "usv/model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

double zeroth_moment(const WaveSpec& waves) {
  const double omega_p = 2 * kPi / waves.peak_period;
  double sum = 0;
  const int n = 20000;
  const double lo = 0.1 * omega_p, hi = 15 * omega_p, h = (hi - lo) / n;
  for (int i = 0; i < n; ++i) sum += wave_spectral_density(waves, lo + (i + 0.5) * h) * h;
  return sum;
}

TEST(WaveSpectrum, SignificantHeightIsFourRootM0) {
  for (const WaveSpectrum kind : {WaveSpectrum::kPiersonMoskowitz, WaveSpectrum::kJonswap}) {
    WaveSpec waves = wave_level(2);
    waves.spectrum = kind;
    const double hs = 4 * std::sqrt(zeroth_moment(waves));
    // PM integrates exactly; the JONSWAP normalisation (1 - 0.287 ln gamma) is a fit (~1 %)
    EXPECT_NEAR(hs, waves.significant_height, 0.02 * waves.significant_height);
  }
}

TEST(WaveSpectrum, PeaksAtThePeakPeriod) {
  const WaveSpec waves = wave_level(3);
  const double omega_p = 2 * kPi / waves.peak_period;
  EXPECT_GT(wave_spectral_density(waves, omega_p), wave_spectral_density(waves, 0.9 * omega_p));
  EXPECT_GT(wave_spectral_density(waves, omega_p), wave_spectral_density(waves, 1.1 * omega_p));
  EXPECT_EQ(wave_spectral_density(wave_level(0), omega_p), 0.0);
}

TEST(WaveLevels, GrowFromCalmToLevelThree) {
  double previous_height = -1, previous_period = 0;
  for (int level = 0; level <= 3; ++level) {
    const WaveSpec waves = wave_level(level);
    EXPECT_GT(waves.significant_height, previous_height);
    if (level > 0) {
      EXPECT_GT(waves.peak_period, previous_period);
      // fetch-limited wind sea: steepness Hs / lambda_p between 1/50 and 1/25
      const double wavelength = kGravity * waves.peak_period * waves.peak_period / (2 * kPi);
      EXPECT_GT(waves.significant_height / wavelength, 1.0 / 50);
      EXPECT_LT(waves.significant_height / wavelength, 1.0 / 25);
      EXPECT_GT(wave_band_energy_fraction(waves), 0.85);
      // the highest level stays below the 0.28 m hull
      EXPECT_LT(waves.significant_height, 0.28);
      previous_period = waves.peak_period;
    }
    previous_height = waves.significant_height;
  }
  EXPECT_THROW(wave_level(4), InputError);
}

TEST(WaveLevels, ParseRomanAndArabic) {
  EXPECT_EQ(parse_wave_level("calm"), 0);
  EXPECT_EQ(parse_wave_level("I"), 1);
  EXPECT_EQ(parse_wave_level("ii"), 2);
  EXPECT_EQ(parse_wave_level("3"), 3);
  EXPECT_EQ(wave_level_name(2), "II");
  EXPECT_THROW(parse_wave_level("IV"), InputError);
  EXPECT_THROW(parse_wave_level(""), InputError);
}

}  // namespace
}  // namespace usv

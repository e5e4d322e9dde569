// The [water] table of scenario files and charts: the wave level preset and its overrides, the
// current and the wind (docs/scenario-format.md#water-required).
#include "scenario/water_file.hpp"

#include "usv/error.hpp"
#include "usv/model.hpp"

namespace usv::detail {
namespace {}  // namespace

int read_water(TomlFields t, WaterSpec& water) {
  const std::string level = t.string_or("level", "calm");
  int preset = 0;
  try {
    preset = parse_wave_level(level);
    water.waves = wave_level(preset);
  } catch (const InputError& error) {
    t.fail("level", error.what());
  }
  WaveSpec& w = water.waves;
  w.direction = t.number_or("wave_direction_deg", 0.0, -360.0, 360.0) * kDegree;
  w.significant_height = t.number_or("significant_height_m", w.significant_height, 0.0, 5.0);
  w.peak_period = t.number_or("peak_period_s", w.peak_period, 0.2, 30.0);
  w.spreading = t.number_or("spreading", w.spreading, 0.0, 50.0);
  w.components = static_cast<int>(t.integer_or("components", w.components, 1, kMaxWaveComponents));
  if (w.significant_height > 0 && w.spectrum == WaveSpectrum::kNone) {
    w.spectrum = WaveSpectrum::kJonswap;
  }
  water.density = t.number_or("density_kgpm3", water.density, 900.0, 1100.0);
  water.current_speed = t.number_or("current_speed_mps", 0.0, 0.0, 5.0);
  water.current_direction = t.number_or("current_direction_deg", 0.0, -360.0, 360.0) * kDegree;
  water.wind_speed = t.number_or("wind_speed_mps", 0.0, 0.0, 40.0);
  water.wind_direction = t.number_or("wind_direction_deg", 0.0, -360.0, 360.0) * kDegree;
  water.stokes_drift = t.boolean_or("stokes_drift", true);
  t.finish();
  return preset;
}

}  // namespace usv::detail

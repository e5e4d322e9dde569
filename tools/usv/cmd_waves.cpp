// usv waves: the wave-level presets and their derived statistics (docs/physics.md#wave-levels).
#include "cli_support.hpp"
#include "commands.hpp"

#include "usv/water.hpp"

#include <cstdio>
#include <string>

namespace usv::cli {

void add_waves_command(CLI::App& app) {
  struct Options {
    std::string vessel = USV_DEFAULT_VESSEL;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* waves = app.add_subcommand(
      "waves", "wave levels I-III: spectrum parameters and derived statistics at the hull");
  waves->add_option("--vessel", options->vessel, "vessel file (its draft sets the depth)")
      ->capture_default_str();
  waves->add_flag("--json", options->json, "print JSON");
  waves->callback([options] {
    const Model calm = calm_model(load_vessel_file(options->vessel));
    const double depth = 0.5 * calm.draft;
    nlohmann::json levels = nlohmann::json::array();
    for (int level = 1; level <= 3; ++level) {
      const WaveSpec w = wave_level(level);
      const WaveStatistics s = wave_statistics(w, depth);
      WaterSpec water;
      water.waves = w;
      const Model m = compile_model(load_vessel_file(options->vessel), water);
      levels.push_back(
          {{"level", wave_level_name(level)},
           {"significant_height_m", w.significant_height},
           {"peak_period_s", w.peak_period},
           {"peak_wavelength_m", s.peak_wavelength},
           {"steepness", s.steepness},
           {"spreading_s", w.spreading},
           {"jonswap_gamma", w.jonswap_gamma},
           {"components", m.num_wave_components},
           {"omega_min_radps", m.wave_omega_lo},
           {"omega_max_radps", m.wave_omega_lo + m.num_wave_components * m.wave_domega},
           {"band_energy_fraction", s.band_energy_fraction},
           {"orbital_speed_mps", s.orbital_speed},
           {"stokes_drift_mps", s.stokes_drift}});
    }
    if (options->json) {
      print_json({{"depth_m", depth}, {"levels", levels}});
      return;
    }
    std::printf("Wave levels (JONSWAP, cos^2s spreading); statistics at mid-draft, z = -%.3f m\n",
                depth);
    std::printf("%5s %6s %6s %8s %9s %6s %15s %6s %10s %10s\n", "level", "Hs m", "Tp s", "lambda m",
                "Hs/lambda", "comps", "band rad/s", "energy", "orbital m/s", "Stokes m/s");
    for (const auto& l : levels) {
      std::printf("%5s %6.2f %6.2f %8.2f %9.4f %6d %7.2f - %5.2f %6.3f %10.3f %10.4f\n",
                  l["level"].get<std::string>().c_str(), l["significant_height_m"].get<double>(),
                  l["peak_period_s"].get<double>(), l["peak_wavelength_m"].get<double>(),
                  l["steepness"].get<double>(), l["components"].get<int>(),
                  l["omega_min_radps"].get<double>(), l["omega_max_radps"].get<double>(),
                  l["band_energy_fraction"].get<double>(), l["orbital_speed_mps"].get<double>(),
                  l["stokes_drift_mps"].get<double>());
    }
  });
}

}  // namespace usv::cli

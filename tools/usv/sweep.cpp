// usv sweep: the grid, its batched evaluation, its CSV and pictures.
#include "sweep.hpp"

#include "usvplot/chart.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"
#include "usv/traffic.hpp"
#include "usv/water.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

namespace usv::cli {
namespace {

std::vector<std::string> split_items(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(' ');
    const auto last = item.find_last_not_of(' ');
    if (first == std::string::npos) throw InputError(option + ": an empty item in '" + text + "'");
    items.push_back(item.substr(first, last - first + 1));
  }
  if (items.empty()) throw InputError(option + ": no values in '" + text + "'");
  return items;
}

std::string number_label(double variance) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", variance);
  return text;
}

std::string level_label(int level) {
  return level == 0 ? "calm" : "Level " + wave_level_name(level);
}

// "a,b,c" as numbers, each in [lo, hi]; InputError naming `option`, the item and `what`.
std::vector<double> parse_number_list(const std::string& text, const std::string& option, double lo,
                                      double hi, const std::string& what) {
  std::vector<double> values;
  for (const std::string& item : split_items(text, option)) {
    std::size_t used = 0;
    double value = std::nan("");
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !std::isfinite(value) || value < lo || value > hi) {
      throw InputError(option + ": '" + item + "' is not " + what);
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace

std::vector<int> parse_level_list(const std::string& text, const std::string& option) {
  std::vector<int> levels;
  for (const std::string& item : split_items(text, option)) {
    try {
      levels.push_back(parse_wave_level(item));
    } catch (const InputError& error) {
      throw InputError(option + ": '" + item + "': " + error.what());
    }
  }
  return levels;
}

std::vector<double> parse_noise_list(const std::string& text, const std::string& option) {
  return parse_number_list(text, option, 0, 100, "a variance in [0, 100] m^2");
}

std::vector<int> parse_vessel_list(const std::string& text, const std::string& option) {
  std::vector<int> vessels;
  for (const std::string& item : split_items(text, option)) {
    std::size_t used = 0;
    int value = -1;
    try {
      value = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || value < 0 || value > kMaxTrafficVessels) {
      throw InputError(option + ": '" + item + "' is not a vessel count in [0, " +
                       std::to_string(kMaxTrafficVessels) + "]");
    }
    vessels.push_back(value);
  }
  return vessels;
}

std::vector<double> parse_latency_list(const std::string& text, const std::string& option) {
  std::ostringstream what;
  what << "a delay in [0, " << kMaxObservationDelay << "] s";
  return parse_number_list(text, option, 0, kMaxObservationDelay, what.str());
}

std::vector<double> parse_spread_list(const std::string& text, const std::string& option) {
  std::ostringstream what;
  what << "a spread in [0, " << kMaxVesselSpread << "]";
  return parse_number_list(text, option, 0, kMaxVesselSpread, what.str());
}

std::vector<rl::EvalCell> sweep_cells(const SweepGrid& grid) {
  std::vector<rl::EvalCell> cells;
  for (const int level : grid.levels) {
    for (const double variance : grid.noise) {
      for (const int vessels : grid.vessels) {
        for (const double latency : grid.latency) {
          for (const double spread : grid.vessel_spread) {
            cells.push_back(rl::EvalCell{level, variance, vessels, latency, spread});
          }
        }
      }
    }
  }
  return cells;
}

std::vector<rl::EvalResult> run_sweep(const ScenarioSpec& scenario, rl::Controller& controller,
                                      const SweepGrid& grid, const rl::EvalSpec& spec) {
  return rl::evaluate_cells(scenario, controller, sweep_cells(grid), spec);
}

std::string sweep_csv(const std::vector<rl::EvalResult>& results) {
  std::ostringstream csv;
  csv.precision(6);
  csv << "wave_level,noise_variance,episodes,success,collision,lost,"
         "success_rate,success_ci_low,success_ci_high,collision_rate,collision_ci_low,"
         "collision_ci_high,lost_rate,lost_ci_low,lost_ci_high,"
         "collision_buoy,collision_drum,collision_reef,mean_time_s,mean_path_m,mean_return,"
         "diverged,diverged_rate,diverged_ci_low,diverged_ci_high,vessels,"
         "collision_vessel,latency_s,vessel_spread\n";  // appended: read by name
  for (const rl::EvalResult& r : results) {
    const double n = r.episodes;
    csv << wave_level_name(r.cell.wave_level) << ',' << r.cell.noise_variance << ',' << r.episodes
        << ',' << r.success << ',' << r.collision << ',' << r.lost << ',' << r.success / n << ','
        << r.success_ci.low << ',' << r.success_ci.high << ',' << r.collision / n << ','
        << r.collision_ci.low << ',' << r.collision_ci.high << ',' << r.lost / n << ','
        << r.lost_ci.low << ',' << r.lost_ci.high << ',' << r.collisions_by_kind[0] << ','
        << r.collisions_by_kind[1] << ',' << r.collisions_by_kind[2] << ',' << r.time_to_goal_s.mean
        << ',' << r.path_length_m.mean << ',' << r.mean_return << ',' << r.diverged << ','
        << r.diverged / n << ',' << r.diverged_ci.low << ',' << r.diverged_ci.high << ','
        << r.cell.vessels << ',' << r.collisions_by_kind[static_cast<int>(ObstacleKind::kVessel)]
        << ',' << std::max(0.0, r.cell.latency) << ',' << std::max(0.0, r.cell.vessel_spread)
        << '\n';
  }
  return csv.str();
}

namespace {

// Success, collision and lost bars with their 95 % intervals, one group per category.
plot::BarChart outcome_bars(const std::string& title, const std::string& x_label,
                            const std::vector<std::string>& categories,
                            const std::vector<const rl::EvalResult*>& cells) {
  const char* outcome_names[3] = {"success", "collision", "lost"};
  const plot::Color outcome_colors[3] = {{0.2, 0.6, 0.3}, {0.8, 0.25, 0.2}, {0.55, 0.55, 0.6}};
  plot::BarChart chart;
  chart.title = title;
  chart.x_label = x_label;
  chart.y_label = "episodes (%)";
  chart.categories = categories;
  chart.y_limits = {0.0, 100.0};
  for (int k = 0; k < 3; ++k) {
    plot::BarSeries series;
    series.label = outcome_names[k];
    series.color = outcome_colors[k];
    for (const rl::EvalResult* r : cells) {
      const int count = k == 0 ? r->success : k == 1 ? r->collision : r->lost;
      const rl::Interval ci = k == 0 ? r->success_ci : k == 1 ? r->collision_ci : r->lost_ci;
      series.values.push_back(100.0 * count / r->episodes);
      series.lower.push_back(100.0 * ci.low);
      series.upper.push_back(100.0 * ci.high);
    }
    chart.series.push_back(series);
  }
  return chart;
}

}  // namespace

void write_sweep(const std::string& dir, const SweepGrid& grid,
                 const std::vector<rl::EvalResult>& results, const std::string& method) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(dir + ": cannot create the folder: " + error.message());
  const std::size_t columns = grid.noise.size(), depth = grid.vessels.size();
  const std::size_t delays = grid.latency.size(), spreads = grid.vessel_spread.size();
  const auto cell = [&](std::size_t i, std::size_t j, std::size_t k, std::size_t l, std::size_t m) {
    return &results[(((i * columns + j) * depth + k) * delays + l) * spreads + m];
  };
  std::vector<std::string> noise_names;
  for (const double v : grid.noise) noise_names.push_back(number_label(v));
  const std::string on = method + " on " + results.front().scenario;
  const std::string per_bar =
      " (" + std::to_string(results.front().episodes) + " episodes per bar, 95 % intervals)";

  plot::Figure bars;
  bars.title = on + ": outcomes by lidar noise" + per_bar;
  bars.columns = grid.levels.size() > 2 ? 2 : 0;
  for (std::size_t i = 0; i < grid.levels.size(); ++i) {
    std::vector<const rl::EvalResult*> row;
    for (std::size_t j = 0; j < columns; ++j) row.push_back(cell(i, j, 0, 0, 0));
    bars.panels.push_back(
        outcome_bars(level_label(grid.levels[i]), "lidar noise variance (m^2)", noise_names, row));
  }

  plot::HeatMap map;
  map.title = on + ": success rate (%)";
  map.x_label = "lidar noise variance (m^2)";
  map.y_label = "wave level";
  map.colorbar_label = "success (%)";
  map.column_labels = noise_names;
  map.value_limits = {0.0, 100.0};
  map.decimals = 0;
  for (std::size_t i = 0; i < grid.levels.size(); ++i) {
    map.row_labels.push_back(level_label(grid.levels[i]));
    std::vector<double> row;
    for (std::size_t j = 0; j < columns; ++j) {
      row.push_back(100.0 * cell(i, j, 0, 0, 0)->success / cell(i, j, 0, 0, 0)->episodes);
    }
    map.values.push_back(row);
  }

  const std::filesystem::path out(dir);
  // the outcomes along one more axis, at the first noise variance and the first of the others
  const auto along = [&](const std::string& what, const std::string& x_label,
                         const std::vector<std::string>& names,
                         const std::function<const rl::EvalResult*(std::size_t, std::size_t)>& at,
                         const std::string& file) {
    plot::Figure figure;
    figure.title = on + ": outcomes by " + what + per_bar;
    figure.columns = grid.levels.size() > 2 ? 2 : 0;
    for (std::size_t i = 0; i < grid.levels.size(); ++i) {
      std::vector<const rl::EvalResult*> row;
      for (std::size_t a = 0; a < names.size(); ++a) row.push_back(at(i, a));
      figure.panels.push_back(
          outcome_bars(level_label(grid.levels[i]) + ", lidar noise " + noise_names[0] + " m^2",
                       x_label, names, row));
    }
    plot::save_figure(figure, (out / file).string());
  };
  if (depth > 1) {
    std::vector<std::string> counts;
    for (std::size_t k = 0; k < depth; ++k) {
      counts.push_back(std::to_string(cell(0, 0, k, 0, 0)->cell.vessels));
    }
    along(
        "traffic vessels per world", "traffic vessels per world", counts,
        [&](std::size_t i, std::size_t k) { return cell(i, 0, k, 0, 0); },
        "outcomes_by_vessels.svg");
  }
  if (delays > 1) {
    std::vector<std::string> names;
    for (const double d : grid.latency) names.push_back(std::to_string(std::lround(1000 * d)));
    along(
        "sensing delay", "sensing delay (ms)", names,
        [&](std::size_t i, std::size_t l) { return cell(i, 0, 0, l, 0); },
        "outcomes_by_latency.svg");
  }
  if (spreads > 1) {
    std::vector<std::string> names;
    for (const double v : grid.vessel_spread) names.push_back(number_label(v));
    along(
        "vessel spread", "vessel factors within +- spread", names,
        [&](std::size_t i, std::size_t m) { return cell(i, 0, 0, 0, m); },
        "outcomes_by_vessel_spread.svg");
  }
  plot::save_figure(bars, (out / "outcomes_by_noise.svg").string());
  plot::save_chart(map, (out / "success_heatmap.svg").string());
  write_file_atomic((out / "sweep.csv").string(), sweep_csv(results));
}

}  // namespace usv::cli

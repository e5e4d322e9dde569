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

// The results of a grid as write_sweep lays them out: noise fastest, then vessel counts,
// delays and vessel spreads, wave levels slowest.
struct SweepCells {
  const SweepGrid& grid;
  const std::vector<rl::EvalResult>& results;
  std::string on;       // "<method> on <scenario>"
  std::string per_bar;  // " (<n> episodes per bar, 95 % intervals)"
  std::vector<std::string> noise_names;

  const rl::EvalResult* at(std::size_t level, std::size_t noise, std::size_t vessels,
                           std::size_t delay, std::size_t spread) const {
    const std::size_t index =
        (((level * grid.noise.size() + noise) * grid.vessels.size() + vessels) *
             grid.latency.size() +
         delay) *
            grid.vessel_spread.size() +
        spread;
    return &results[index];
  }
  int figure_columns() const { return grid.levels.size() > 2 ? 2 : 0; }
};

plot::Figure noise_bars(const SweepCells& c) {
  plot::Figure bars;
  bars.title = c.on + ": outcomes by lidar noise" + c.per_bar;
  bars.columns = c.figure_columns();
  for (std::size_t i = 0; i < c.grid.levels.size(); ++i) {
    std::vector<const rl::EvalResult*> row;
    for (std::size_t j = 0; j < c.grid.noise.size(); ++j) row.push_back(c.at(i, j, 0, 0, 0));
    bars.panels.push_back(outcome_bars(level_label(c.grid.levels[i]), "lidar noise variance (m^2)",
                                       c.noise_names, row));
  }
  return bars;
}

plot::HeatMap success_map(const SweepCells& c) {
  plot::HeatMap map;
  map.title = c.on + ": success rate (%)";
  map.x_label = "lidar noise variance (m^2)";
  map.y_label = "wave level";
  map.colorbar_label = "success (%)";
  map.column_labels = c.noise_names;
  map.value_limits = {0.0, 100.0};
  map.decimals = 0;
  for (std::size_t i = 0; i < c.grid.levels.size(); ++i) {
    map.row_labels.push_back(level_label(c.grid.levels[i]));
    std::vector<double> row;
    for (std::size_t j = 0; j < c.grid.noise.size(); ++j) {
      const rl::EvalResult* r = c.at(i, j, 0, 0, 0);
      row.push_back(100.0 * r->success / r->episodes);
    }
    map.values.push_back(row);
  }
  return map;
}

// The outcomes along one more axis (`names` its values), at the first noise variance and the
// first of the other axes; `at(level, a)` is the cell of value a.
plot::Figure axis_bars(const SweepCells& c, const std::string& what, const std::string& x_label,
                       const std::vector<std::string>& names,
                       const std::function<const rl::EvalResult*(std::size_t, std::size_t)>& at) {
  plot::Figure figure;
  figure.title = c.on + ": outcomes by " + what + c.per_bar;
  figure.columns = c.figure_columns();
  for (std::size_t i = 0; i < c.grid.levels.size(); ++i) {
    std::vector<const rl::EvalResult*> row;
    for (std::size_t a = 0; a < names.size(); ++a) row.push_back(at(i, a));
    figure.panels.push_back(
        outcome_bars(level_label(c.grid.levels[i]) + ", lidar noise " + c.noise_names[0] + " m^2",
                     x_label, names, row));
  }
  return figure;
}

// One figure for each of the vessel count, delay and vessel spread axes that has more than one
// value.
void save_axis_figures(const SweepCells& c, const std::filesystem::path& out) {
  const SweepGrid& g = c.grid;
  if (g.vessels.size() > 1) {
    std::vector<std::string> counts;
    for (std::size_t k = 0; k < g.vessels.size(); ++k) {
      counts.push_back(std::to_string(c.at(0, 0, k, 0, 0)->cell.vessels));
    }
    plot::save_figure(axis_bars(c, "traffic vessels per world", "traffic vessels per world", counts,
                                [&](std::size_t i, std::size_t k) { return c.at(i, 0, k, 0, 0); }),
                      (out / "outcomes_by_vessels.svg").string());
  }
  if (g.latency.size() > 1) {
    std::vector<std::string> names;
    for (const double d : g.latency) names.push_back(std::to_string(std::lround(1000 * d)));
    plot::save_figure(axis_bars(c, "sensing delay", "sensing delay (ms)", names,
                                [&](std::size_t i, std::size_t l) { return c.at(i, 0, 0, l, 0); }),
                      (out / "outcomes_by_latency.svg").string());
  }
  if (g.vessel_spread.size() > 1) {
    std::vector<std::string> names;
    for (const double v : g.vessel_spread) names.push_back(number_label(v));
    plot::save_figure(axis_bars(c, "vessel spread", "vessel factors within +- spread", names,
                                [&](std::size_t i, std::size_t m) { return c.at(i, 0, 0, 0, m); }),
                      (out / "outcomes_by_vessel_spread.svg").string());
  }
}

}  // namespace

void write_sweep(const std::string& dir, const SweepGrid& grid,
                 const std::vector<rl::EvalResult>& results, const std::string& method) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(dir + ": cannot create the folder: " + error.message());
  SweepCells cells{
      grid,
      results,
      method + " on " + results.front().scenario,
      " (" + std::to_string(results.front().episodes) + " episodes per bar, 95 % intervals)",
      {}};
  for (const double v : grid.noise) cells.noise_names.push_back(number_label(v));
  const std::filesystem::path out(dir);
  save_axis_figures(cells, out);
  plot::save_figure(noise_bars(cells), (out / "outcomes_by_noise.svg").string());
  plot::save_chart(success_map(cells), (out / "success_heatmap.svg").string());
  write_file_atomic((out / "sweep.csv").string(), sweep_csv(results));
}

}  // namespace usv::cli

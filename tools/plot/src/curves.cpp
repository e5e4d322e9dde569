// Learning curves: runs from metrics.csv, smoothing, and seeds on one grid (usvplot/curves.hpp).
#include "usvplot/curves.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Columns that `usv train` averages over the episodes finished in an update; with none
// finished it writes 0, which is not a measurement.
bool per_episode(const std::string& column) {
  return column == "mean_return" || column == "success_rate" || column == "collision_rate" ||
         column == "lost_rate" || column.rfind("term_", 0) == 0;
}

}  // namespace

std::vector<double> moving_average(const std::vector<double>& y, int window) {
  if (window < 1)
    throw InputError("moving average: the window must be >= 1 (got " + std::to_string(window) +
                     ")");
  std::vector<double> out(y.size(), kNaN);
  for (std::size_t i = 0; i < y.size(); ++i) {
    double sum = 0;
    int count = 0;
    const std::size_t first = i + 1 >= static_cast<std::size_t>(window) ? i + 1 - window : 0;
    for (std::size_t k = first; k <= i; ++k) {
      if (!std::isfinite(y[k])) continue;
      sum += y[k];
      ++count;
    }
    if (count > 0) out[i] = sum / count;
  }
  return out;
}

std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& grid) {
  std::vector<double> out(grid.size(), kNaN);
  if (x.empty()) return out;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double g = grid[i];
    if (!(g >= x.front() && g <= x.back())) continue;
    const auto upper = std::lower_bound(x.begin(), x.end(), g);
    const std::size_t k = static_cast<std::size_t>(upper - x.begin());
    if (*upper == g) {
      out[i] = y[k];
      continue;
    }
    const double f = (g - x[k - 1]) / (x[k] - x[k - 1]);
    out[i] = y[k - 1] + f * (y[k] - y[k - 1]);
  }
  return out;
}

Curve load_curve(const std::string& metrics_csv, const std::string& column, int smooth) {
  const CsvTable table = read_csv_table(metrics_csv);
  const std::size_t steps = table.column("env_steps");
  const std::size_t value = table.column(column);
  const bool drop_empty =
      per_episode(column) &&
      table.header.end() != std::find(table.header.begin(), table.header.end(), "episodes");
  const std::size_t episodes = drop_empty ? table.column("episodes") : 0;
  Curve run;
  run.path = metrics_csv;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    const std::string where = metrics_csv + ":" + std::to_string(r + 2) + ": ";
    if (!std::isfinite(row[steps])) throw InputError(where + "env_steps is not finite");
    if (!run.x.empty() && !(row[steps] > run.x.back())) {
      throw InputError(where + "env_steps must increase from row to row");
    }
    if (drop_empty && row[episodes] <= 0) continue;
    run.x.push_back(row[steps]);
    run.y.push_back(row[value]);
  }
  if (run.x.empty()) {
    throw InputError(metrics_csv + ": no rows with data for column \"" + column + "\"" +
                     (drop_empty ? " (no update finished an episode)" : ""));
  }
  run.y = moving_average(run.y, smooth);
  return run;
}

Series aggregate_runs(const std::string& label, const std::vector<Curve>& runs) {
  if (runs.empty()) throw InputError("series \"" + label + "\": no runs");
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  const Curve* longest = &runs.front();
  for (const Curve& run : runs) {
    if (run.x.empty()) throw InputError(run.path + ": no data");
    lo = std::max(lo, run.x.front());
    hi = std::min(hi, run.x.back());
    if (run.x.size() > longest->x.size()) longest = &run;
  }
  if (lo > hi) {
    throw InputError("series \"" + label + "\": the runs share no range of env_steps (" +
                     runs.front().path + " and the others do not overlap)");
  }
  Series series;
  series.label = label;
  for (const double x : longest->x) {
    if (x >= lo && x <= hi) series.x.push_back(x);
  }
  std::vector<std::vector<double>> values;
  for (const Curve& run : runs) values.push_back(interpolate(run.x, run.y, series.x));
  const bool band = runs.size() > 1;
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    double sum = 0, low = kNaN, high = kNaN;
    int count = 0;
    for (const auto& v : values) {
      if (!std::isfinite(v[i])) continue;
      sum += v[i];
      low = count == 0 ? v[i] : std::min(low, v[i]);
      high = count == 0 ? v[i] : std::max(high, v[i]);
      ++count;
    }
    series.y.push_back(count > 0 ? sum / count : kNaN);
    if (band) {
      series.lower.push_back(low);
      series.upper.push_back(high);
    }
  }
  return series;
}

}  // namespace usv::plot

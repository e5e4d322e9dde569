#pragma once
/// @file curves.hpp
/// Learning curves from the metrics.csv files of `usv train`: reading them strictly, smoothing,
/// putting seeds on one env_steps grid, and the reward-curve picture of a training run.

#include "usvplot/chart.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace usv::plot {

/// A numeric CSV file: one header line, then rows of numbers ("nan" and "inf" allowed).
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // rows[i] has header.size() values

  /// The index of column `name`; InputError naming the file and the columns it has otherwise.
  std::size_t column(const std::string& name) const;
};

/// Reads `path`. Refuses (InputError "FILE:LINE: column N (NAME): ...") a missing or empty file,
/// a row with the wrong number of cells, an empty cell and a cell that is not a number.
CsvTable read_csv_table(const std::string& path);

/// One training run's curve: `column` against env_steps. Rows without finished episodes are
/// dropped for the per-episode columns (mean_return, *_rate, term_*), whose 0 there means
/// "no data", not a measurement. Then a trailing moving average over `smooth` rows (1: none).
struct Curve {
  std::string path;
  std::vector<double> x, y;
};
Curve load_curve(const std::string& metrics_csv, const std::string& column, int smooth);

/// Trailing moving average: out[i] is the mean of the last min(window, i + 1) finite values up
/// to i. window >= 1.
std::vector<double> moving_average(const std::vector<double>& y, int window);

/// Piecewise-linear y(x) at `grid` (x increasing); NaN outside [x.front(), x.back()].
std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& grid);

/// The seeds of one method as one series: the runs are interpolated onto the env_steps of the
/// longest run, within the range all runs cover; y is their mean and the band their min-max
/// (no band for a single run). InputError if the runs do not overlap.
Series aggregate_runs(const std::string& label, const std::vector<Curve>& runs);

/// The picture `usv train` writes beside metrics.csv: mean episode return and success rate
/// against environment steps, side by side, each per update (faint) and smoothed over 5
/// updates.
void save_reward_curve(const std::string& metrics_csv, const std::string& out_path);

}  // namespace usv::plot

// usv plot: pictures of results (docs/cli.md). `usv plot curves` draws learning curves of
// `usv train` runs, seeds of one method as its mean and min-max band.
#include "commands.hpp"
#include "usvplot/chart.hpp"
#include "usvplot/curves.hpp"

#include "usv/error.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace usv::cli {
namespace {

// A run is its folder (holding metrics.csv, as `usv train --out` leaves it) or the file itself.
std::string metrics_path(const std::string& run) {
  std::error_code error;
  if (std::filesystem::is_directory(run, error)) {
    return (std::filesystem::path(run) / "metrics.csv").string();
  }
  return run;
}

// A series without --label is named after its first run's folder.
std::string default_label(const std::string& run) {
  std::filesystem::path path = std::filesystem::path(run).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();  // "runs/ppo/"
  if (path.filename() == "metrics.csv" && path.has_parent_path()) path = path.parent_path();
  return path.filename().string();
}

// The y label for a metrics.csv column: the common ones spelled out, others as written.
std::string column_label(const std::string& column) {
  if (column == "mean_return") return "mean episode return";
  if (column == "success_rate") return "success rate";
  if (column == "collision_rate") return "collision rate";
  if (column == "lost_rate") return "lost rate";
  return column;
}

}  // namespace

void add_plot_command(CLI::App& app) {
  CLI::App* plot = app.add_subcommand("plot", "draw pictures of results (SVG or PNG by extension)");
  plot->require_subcommand(1);

  struct Options {
    std::vector<std::vector<std::string>> runs;
    std::vector<std::string> labels;
    std::string column = "mean_return";
    int smooth = 5;
    std::string out;
    std::string title;
    std::string x_label = "environment steps";
    std::string y_label;
  };
  auto options = std::make_shared<Options>();
  CLI::App* curves = plot->add_subcommand(
      "curves",
      "learning curves from metrics.csv of `usv train` runs: each --runs is one series whose "
      "runs (seeds) are drawn as their mean and min-max band");
  curves
      ->add_option("--runs", options->runs,
                   "run folders (or metrics.csv files) of one series, comma-separated; repeat "
                   "for more series")
      ->delimiter(',')
      ->required();
  curves->add_option("--label", options->labels,
                     "legend label of each series, in --runs order (default: the first run's "
                     "folder name)");
  curves->add_option("--column", options->column, "metrics.csv column on the y axis")
      ->capture_default_str();
  curves->add_option("--smooth", options->smooth, "moving average over K updates (1: none)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  curves->add_option("--out", options->out, "output picture (.svg or .png)")->required();
  curves->add_option("--title", options->title, "chart title");
  curves->add_option("--x-label", options->x_label, "x axis label")->capture_default_str();
  curves->add_option("--y-label", options->y_label, "y axis label (default: from --column)");

  curves->callback([options] {
    if (!options->labels.empty() && options->labels.size() != options->runs.size()) {
      throw InputError("plot curves: " + std::to_string(options->labels.size()) + " --label for " +
                       std::to_string(options->runs.size()) +
                       " --runs (give one label per --runs, or none)");
    }
    plot::LineChart chart;
    chart.title = options->title;
    chart.x_label = options->x_label;
    chart.y_label = options->y_label.empty() ? column_label(options->column) : options->y_label;
    for (std::size_t i = 0; i < options->runs.size(); ++i) {
      std::vector<plot::Curve> runs;
      for (const std::string& run : options->runs[i]) {
        if (run.empty()) throw InputError("plot curves: --runs has an empty run name");
        runs.push_back(plot::load_curve(metrics_path(run), options->column, options->smooth));
      }
      const std::string label =
          options->labels.empty() ? default_label(options->runs[i].front()) : options->labels[i];
      chart.series.push_back(plot::aggregate_runs(label, runs));
    }
    plot::save_chart(chart, options->out);
    std::printf("wrote %s\n", options->out.c_str());
  });
}

}  // namespace usv::cli

// Tests tools/plot curves: strict metrics.csv reading, smoothing, seeds on one grid, and the
// reward-curve picture of `usv train`.
#include "usvplot/curves.hpp"

#include "plot_test_support.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace usv::plot {
namespace {

using testing::read_file;
using testing::ScratchDir;
using testing::write_file;

// A metrics.csv with the trainer's real header; every column but the ones set is 0.
std::string metrics_csv(
    const std::vector<std::vector<double>>& rows /* steps, episodes, return, success */) {
  const std::string header = rl::metrics_header();
  const int columns = 1 + static_cast<int>(std::count(header.begin(), header.end(), ','));
  std::ostringstream out;
  out << header << "\n";
  for (const auto& r : rows) {
    out << r[0] << ",1.5," << r[1] << "," << r[2] << "," << r[3];
    for (int c = 5; c < columns; ++c) out << ",0";
    out << "\n";
  }
  return out.str();
}

std::string error_of(const std::string& path) {
  try {
    read_csv_table(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsTheTrainersColumns) {
  const ScratchDir dir;
  write_file(dir.file("metrics.csv"), metrics_csv({{3000, 4, -20, 0.25}, {6000, 5, 10, 0.4}}));
  const CsvTable table = read_csv_table(dir.file("metrics.csv"));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1][table.column("env_steps")], 6000);
  EXPECT_EQ(table.rows[1][table.column("mean_return")], 10);
  EXPECT_EQ(table.rows[0][table.column("success_rate")], 0.25);
}

TEST(CsvTable, RefusesMalformedFilesNamingFileLineAndColumn) {
  const ScratchDir dir;
  const std::string path = dir.file("metrics.csv");
  write_file(path, "env_steps,wall_s,mean_return\n3000,1,2\n6000,2,abc\n");
  EXPECT_EQ(error_of(path), path + ":3: column 3 (mean_return): \"abc\" is not a number");
  write_file(path, "env_steps,wall_s,mean_return\n3000,1,2\n6000,2\n");
  EXPECT_EQ(error_of(path), path + ":3: 2 cells, the header has 3 (truncated row?)");
  write_file(path, "env_steps,wall_s,mean_return\n3000,,2\n");
  EXPECT_EQ(error_of(path), path + ":2: column 2 (wall_s): empty cell");
  write_file(path, "env_steps,wall_s\n1,2\n\n3,4\n");
  EXPECT_EQ(error_of(path), path + ":3: empty line");
  write_file(path, "");
  EXPECT_EQ(error_of(path), path + ":1: empty file, expected a header line");
  EXPECT_EQ(error_of(dir.file("missing.csv")),
            dir.file("missing.csv") + ": cannot open for reading");
  write_file(path, "env_steps,wall_s\n1,2\n");
  try {
    load_curve(path, "mean_return", 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ":1: no column \"mean_return\" (the header has: env_steps, wall_s)");
  }
  // A trailing newline, Windows line ends and nan (written by a diverged run) are fine.
  write_file(path, "env_steps,value_loss\r\n1,nan\r\n2,3\r\n\r\n");
  EXPECT_EQ(read_csv_table(path).rows.size(), 2u);
  EXPECT_TRUE(std::isnan(read_csv_table(path).rows[0][1]));
}

TEST(Curves, MovingAverageIsTrailing) {
  EXPECT_EQ(moving_average({1, 2, 3, 4, 5}, 2), (std::vector<double>{1, 1.5, 2.5, 3.5, 4.5}));
  EXPECT_EQ(moving_average({1, 2, 3}, 1), (std::vector<double>{1, 2, 3}));
  const std::vector<double> gaps = moving_average({1, NAN, 3}, 2);
  EXPECT_EQ(gaps[1], 1);
  EXPECT_EQ(gaps[2], 3);
  EXPECT_THROW(moving_average({1}, 0), InputError);
}

TEST(Curves, InterpolateInsideAndNanOutside) {
  const std::vector<double> v = interpolate({0, 10, 20}, {0, 1, 3}, {-1, 0, 5, 10, 15, 20, 21});
  EXPECT_TRUE(std::isnan(v[0]));
  EXPECT_EQ(v[1], 0);
  EXPECT_EQ(v[2], 0.5);
  EXPECT_EQ(v[3], 1);
  EXPECT_EQ(v[4], 2);
  EXPECT_EQ(v[5], 3);
  EXPECT_TRUE(std::isnan(v[6]));
}

TEST(Curves, SeedsAreAveragedOnTheCommonRangeWithAMinMaxBand) {
  const Curve a{"a", {0, 10, 20, 30}, {0, 1, 2, 3}};
  const Curve b{"b", {5, 15, 25}, {2, 2, 2}};  // shorter: the grid is a's steps within [5, 25]
  const Series s = aggregate_runs("ppo", {a, b});
  EXPECT_EQ(s.label, "ppo");
  EXPECT_EQ(s.x, (std::vector<double>{10, 20}));
  EXPECT_EQ(s.y, (std::vector<double>{1.5, 2}));
  EXPECT_EQ(s.lower, (std::vector<double>{1, 2}));
  EXPECT_EQ(s.upper, (std::vector<double>{2, 2}));
  EXPECT_TRUE(aggregate_runs("one", {a}).lower.empty());  // one seed: no band
  EXPECT_THROW(aggregate_runs("apart", {Curve{"c", {0, 1}, {0, 0}}, Curve{"d", {2, 3}, {0, 0}}}),
               InputError);
}

TEST(Curves, UpdatesWithoutEpisodesAreNotZeroReturns) {
  const ScratchDir dir;
  write_file(dir.file("metrics.csv"),
             metrics_csv({{3000, 0, 0, 0}, {6000, 2, -10, 0.5}, {9000, 4, 20, 1}}));
  const Curve run = load_curve(dir.file("metrics.csv"), "mean_return", 1);
  EXPECT_EQ(run.x, (std::vector<double>{6000, 9000}));
  EXPECT_EQ(run.y, (std::vector<double>{-10, 20}));
  // Losses are measured every update, episodes or not.
  EXPECT_EQ(load_curve(dir.file("metrics.csv"), "value_loss", 1).x.size(), 3u);
  write_file(dir.file("metrics.csv"), metrics_csv({{3000, 1, 0, 0}, {3000, 2, 1, 1}}));
  EXPECT_THROW(load_curve(dir.file("metrics.csv"), "mean_return", 1), InputError);
}

TEST(RewardCurve, TwoPanelsOfTwoLinesEach) {
  const ScratchDir dir;
  std::vector<std::vector<double>> rows;
  for (int i = 1; i <= 30; ++i) rows.push_back({3000.0 * i, 5, -50 + 4.0 * i, i / 30.0});
  write_file(dir.file("metrics.csv"), metrics_csv(rows));
  save_reward_curve(dir.file("metrics.csv"), dir.file("reward_curve.svg"));
  const std::string svg = read_file(dir.file("reward_curve.svg"));
  // Per panel: the faint per-update line and its mean, both in the first cycle colour.
  EXPECT_EQ(testing::line_paths(svg, cycle_color(0)), 4);
  EXPECT_NE(svg.find("width=\"920pt\""), std::string::npos);
  save_reward_curve(dir.file("metrics.csv"), dir.file("reward_curve.png"));
  EXPECT_EQ(testing::png_size(read_file(dir.file("reward_curve.png"))), std::make_pair(1840, 680));
}

}  // namespace
}  // namespace usv::plot

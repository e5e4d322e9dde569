// Tests `usv plot curves`: series from run folders, and refusals with a non-zero exit.
#include "plot_test_support.hpp"
#include "support/usv_cli.hpp"
#include "usvplot/color.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

namespace usv::plot {
namespace {

using testing::read_file;
using testing::ScratchDir;
using testing::write_file;

using usv::test::CommandResult;
using usv::test::usv;

// A run folder as `usv train --out` leaves it, with a header cut down to what the plot reads.
void write_run(const ScratchDir& dir, const std::string& name, double slope) {
  std::filesystem::create_directories(dir.path() / name);
  std::string csv = "env_steps,wall_s,episodes,mean_return,success_rate\n";
  for (int i = 1; i <= 12; ++i) {
    csv += std::to_string(3000 * i) + ",1," + std::to_string(3 + i % 2) + "," +
           std::to_string(slope * i - 40) + "," + std::to_string(i / 12.0) + "\n";
  }
  write_file(dir.file(name + "/metrics.csv"), csv);
}

TEST(PlotCurves, OneSeriesPerRunsWithABandWhereThereAreSeeds) {
  const ScratchDir dir;
  write_run(dir, "ppo_s1", 2);
  write_run(dir, "ppo_s2", 3);
  write_run(dir, "demo_s1", 5);
  const CommandResult r =
      usv("plot curves --runs " + dir.file("ppo_s1") + "," + dir.file("ppo_s2") +
          " --label ppo --runs " + dir.file("demo_s1/metrics.csv") +
          " --label ppo-demo --smooth 3 --title Phase1 --out " + dir.file("curves.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote"), std::string::npos);
  const std::string svg = read_file(dir.file("curves.svg"));
  EXPECT_EQ(testing::line_paths(svg, cycle_color(0)), 1);
  EXPECT_EQ(testing::line_paths(svg, cycle_color(1)), 1);
  EXPECT_EQ(testing::band_paths(svg, cycle_color(0)), 1);  // two seeds
  EXPECT_EQ(testing::band_paths(svg, cycle_color(1)), 0);  // one run

  const CommandResult png = usv("plot curves --runs " + dir.file("ppo_s1") +
                                " --column success_rate --out " + dir.file("rate.png"));
  ASSERT_EQ(png.exit_code, 0) << png.output;
  EXPECT_EQ(testing::png_size(read_file(dir.file("rate.png"))), std::make_pair(1040, 760));
}

TEST(PlotCurves, MalformedCsvIsRefusedNamingFileLineAndColumnAndWritesNothing) {
  const ScratchDir dir;
  write_run(dir, "bad", 1);
  write_file(dir.file("bad/metrics.csv"),
             "env_steps,wall_s,episodes,mean_return\n3000,1,2,-5\n6000,1,2,oops\n");
  const CommandResult r =
      usv("plot curves --runs " + dir.file("bad") + " --out " + dir.file("curves.svg"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir.file("bad/metrics.csv") + ":3: column 4 (mean_return): \"oops\""),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("curves.svg")));

  write_run(dir, "good", 1);
  const CommandResult column = usv("plot curves --runs " + dir.file("good") +
                                   " --column no_such --out " + dir.file("curves.svg"));
  EXPECT_EQ(column.exit_code, 2);
  EXPECT_NE(column.output.find("good/metrics.csv:1: no column \"no_such\""), std::string::npos)
      << column.output;
  const CommandResult labels = usv("plot curves --runs " + dir.file("good") +
                                   " --label a --label b --out " + dir.file("curves.svg"));
  EXPECT_EQ(labels.exit_code, 2);
  EXPECT_NE(labels.output.find("2 --label for 1 --runs"), std::string::npos) << labels.output;
  const CommandResult format =
      usv("plot curves --runs " + dir.file("good") + " --out " + dir.file("curves.pdf"));
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.output.find("expected .svg or .png"), std::string::npos) << format.output;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"bad", "good"}));
}

}  // namespace
}  // namespace usv::plot

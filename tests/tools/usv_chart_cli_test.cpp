// Tests tools/usv/cmd_chart.cpp, cmd_bench_plan.cpp and cmd_bench_chart.cpp: usv chart check
// (counts, plans, picture), chart generate (a file that reads back), bench plan --json, bench
// chart (the env on a chart, the index candidates agreeing), and a bad chart's message.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using usv::test::CommandResult;
using usv::test::usv;

const std::string kHarbour = std::string(USV_SCENARIO_DIR) + "/maps/harbour.toml";

// A file in a folder of its own (support/scratch_dir.hpp).
std::string scratch(const std::string& name) {
  return (usv::test::scratch_folder("chart_cli") / name).string();
}

TEST(ChartCli, CheckCountsPlansAndDrawsTheHarbour) {
  const std::string picture = scratch("harbour.svg");
  const CommandResult r =
      usv("chart check " + kHarbour + " --plan --cell 2 --json --picture " + picture, false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_GE(json["charted"].get<int>(), 500);
  EXPECT_GE(json["uncharted"].get<int>(), 100);
  EXPECT_EQ(json["charted_by_kind"]["coastline"].get<int>(), 1);
  ASSERT_EQ(json["plans"].size(), 4u);
  for (const auto& p : json["plans"]) EXPECT_EQ(p["status"], "found") << p["message"];
  EXPECT_GT(std::filesystem::file_size(picture), 1000u);
  std::filesystem::remove(picture);
}

TEST(ChartCli, GeneratesARandomChartThatChecks) {
  const std::string file = scratch("random.toml");
  CommandResult r = usv("chart generate --size 1000 --density 50 --seed 3 --out " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = usv("chart check " + file + " --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(nlohmann::json::parse(r.output)["charted"].get<int>(), 30);
  std::filesystem::remove(file);
}

TEST(ChartCli, BenchPlanPrintsItsTimes) {
  const CommandResult r =
      usv("bench plan --map " + kHarbour + " --cell 2 --pairs 2 --builds 1 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["pairs"].get<int>(), 2);
  EXPECT_GT(json["plan_s"].get<double>(), 0);
  EXPECT_EQ(json["grid"][0].get<int>(), 600);
}

TEST(ChartCli, BenchChartComparesTheEnvOnAChartAndTheIndexes) {
  CommandResult r = usv(
      "bench chart --obstacles 2000 --worlds 32 --threads 1 --steps 5 --repeats 1 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto json = nlohmann::json::parse(r.output);
  EXPECT_GT(json["steps_per_s"].get<double>(), 0);
  EXPECT_GT(json["compare_steps_per_s"].get<double>(), 0);
  EXPECT_NE(json["compare"].get<std::string>().find("obstacles"), std::string::npos);
  r = usv("bench chart --indexes --obstacles 2000 --poses 200 --repeats 1 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  json = nlohmann::json::parse(r.output);
  ASSERT_EQ(json["indexes"].size(), 7u);  // brute force, FCL's tree, five grids
  for (const auto& index : json["indexes"]) {
    EXPECT_TRUE(index["same_answers"].get<bool>()) << index["index"];
  }
  r = usv("bench chart --obstacles -3");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--obstacles: Value -3 not in range"), std::string::npos) << r.output;
}

TEST(ChartCli, ABadChartFailsNamingLineAndKey) {
  const std::string file = scratch("bad.toml");
  std::ofstream(file) << "[chart]\nname = \"x\"\nwidth_m = 500\nheight_m = 1000\n";
  const CommandResult r = usv("chart check " + file);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(file + ":3: chart.width_m: value 500 out of range [1000, 100000]"),
            std::string::npos)
      << r.output;
  std::filesystem::remove(file);
}

}  // namespace

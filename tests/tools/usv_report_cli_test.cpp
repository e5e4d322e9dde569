// Tests `usv sweep` and `usv report --quick` end to end: the sweep grid's CSV and pictures, its
// refusals, and a whole CI-sized reproduction report with every table and picture in place.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace usv::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    std::string cell;
    while (std::getline(cells_in, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(UsvSweepCli, EveryCellOfTheGridIsEvaluatedAndDrawn) {
  const ScratchDir dir;
  const CommandResult r =
      usv("sweep --scenario phase1 --algo dwa --levels calm,I,III --noise 0,1.0 "
          "--episodes 6 --seed 2 --threads 2 --out " +
          dir.file("sweep"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(dir.file("sweep/sweep.csv"));
  ASSERT_EQ(rows.size(), 1u + 6u);  // header, then level-major cells
  EXPECT_EQ(rows[0][0], "wave_level");
  ASSERT_EQ(rows[0].size(), 29u);
  EXPECT_EQ(rows[0][21], "diverged");
  EXPECT_EQ(rows[0][25], "vessels");  // no traffic: 0 vessels per world
  EXPECT_EQ(rows[0][27], "latency_s");
  EXPECT_EQ(rows[0][28], "vessel_spread");
  const std::vector<std::pair<std::string, std::string>> cells = {
      {"calm", "0"}, {"calm", "1"}, {"I", "0"}, {"I", "1"}, {"III", "0"}, {"III", "1"}};
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& row = rows[c + 1];
    EXPECT_EQ(row[0], cells[c].first);
    EXPECT_EQ(row[1], cells[c].second);
    EXPECT_EQ(row[2], "6");
    // diverged is appended after the older columns, and an ordinary scenario never diverges
    EXPECT_EQ(std::stoi(row[3]) + std::stoi(row[4]) + std::stoi(row[5]) + std::stoi(row[21]), 6)
        << "cell " << c;
    EXPECT_EQ(row[21], "0") << "cell " << c;
    EXPECT_EQ(row[27], "0") << "cell " << c;  // the scenario's timing: none
    EXPECT_EQ(row[28], "0") << "cell " << c;  // and its vessel
  }
  for (const char* picture : {"outcomes_by_noise.svg", "success_heatmap.svg"}) {
    EXPECT_NE(read_text(dir.file(std::string("sweep/") + picture)).find("<svg"), std::string::npos)
        << picture;
  }
  // phase 1 is Level I: its cell with noise 1.0 is `usv eval --noise 1.0`, episode for episode
  // (common random numbers: the cell's episode e is world e of eval)
  const CommandResult eval =
      usv("eval --scenario phase1 --algo dwa --noise 1.0 --episodes 6 --seed 2 --threads 1 --json",
          false);
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const std::string counts = "\"success\":" + rows[4][3] + ",\"collision\":" + rows[4][4] +
                             ",\"lost\":" + rows[4][5] + ",";
  EXPECT_NE(eval.output.find(counts), std::string::npos) << eval.output << " against " << counts;
}

// A sweep of DWA on phase 2 at level II along one axis (`axis` "--latency 0,0.3" say), whose
// CSV column `column` reads "0" and "0.3": its second cell equals `usv eval` of the scenario
// written with `settings` (--set lines), episode for episode, and `picture` is drawn.
void expect_second_cell_is(const std::string& axis, std::size_t column, const std::string& picture,
                           const std::string& settings) {
  const ScratchDir dir;
  const CommandResult r = usv("sweep --scenario phase2 --algo dwa --levels II --noise 0 " + axis +
                              " --episodes 12 --seed 3 --threads 2 --out " + dir.file("sweep"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(dir.file("sweep/sweep.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][column], "0");
  EXPECT_EQ(rows[2][column], "0.3");
  EXPECT_NE(read_text(dir.file("sweep/" + picture)).find("<svg"), std::string::npos);
  const CommandResult eval =
      usv("eval --scenario phase2 --algo dwa --episodes 12 --seed 3 --threads 1 --json "
          "--set 'water.level = \"II\"'" +
              settings,
          false);
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const std::string counts = "\"success\":" + rows[2][3] + ",\"collision\":" + rows[2][4] +
                             ",\"lost\":" + rows[2][5] + ",";
  EXPECT_NE(eval.output.find(counts), std::string::npos) << eval.output << " against " << counts;
}

// A latency cell is the scenario written with that delay on every part of the observation.
TEST(UsvSweepCli, ALatencyCellIsTheScenarioWithThatSensingDelay) {
  expect_second_cell_is("--latency 0,0.3", 27, "outcomes_by_latency.svg",
                        " --set 'timing.lidar_delay_s = 0.3' --set 'timing.pose_delay_s = 0.3'");
}

// A vessel-spread cell is the scenario with every vessel factor drawn within that spread.
TEST(UsvSweepCli, AVesselSpreadCellIsTheScenarioWithThatVariation) {
  std::string factors;
  for (const char* factor : {"thrust", "damping", "mass", "nozzle"}) {
    factors += std::string(" --set 'vessel_variation.") + factor + "_scale = [0.7, 1.3]'";
  }
  expect_second_cell_is("--vessel-spread 0,0.3", 28, "outcomes_by_vessel_spread.svg", factors);
}

TEST(UsvSweepCli, BadGridsAreRefusedAndWriteNothing) {
  const ScratchDir dir;
  for (const std::string& grid :
       {std::string("--levels I,IV"), std::string("--noise 0,x"), std::string("--noise 0,-1"),
        std::string("--levels ,I"), std::string("--latency 0,3"), std::string("--latency x")}) {
    const CommandResult r = usv("sweep --scenario phase1 --algo dwa --episodes 2 " + grid +
                                " --out " + dir.file("never"));
    EXPECT_EQ(r.exit_code, 2) << grid << ": " << r.output;
    EXPECT_NE(r.output.find(grid.substr(0, grid.find(' '))), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.file("never"))) << grid;
  }
  const CommandResult neither = usv("sweep --scenario phase1 --out " + dir.file("never"));
  EXPECT_NE(neither.exit_code, 0);
}

// The report of the fixture quick_report (tests/support/quick_report.cmake: `usv report --quick
// --seeds 1 --jobs 2`), which CTest runs before this test.
TEST(UsvReportCli, AQuickReportHasEveryTableAndPicture) {
  const std::string out = std::string(USV_QUICK_REPORT_DIR) + "/report";
  ASSERT_TRUE(fs::exists(out + "/report.md"))
      << "run through ctest, after the fixture quick_report";
  const std::string md = read_text(out + "/report.md");
  for (const char* section :
       {"## Tables 1 and 2",
        "## Reward curves",
        "## The test scenario: every method",
        "## The paper's recipe",
        "## Lidar noise",
        "## Single-line against 3-ring lidar",
        "## Commands",
        "usv train --curriculum paper --phase-steps 3000,3000 --algo sac --seed 1",
        "--algo ppo-demo --profile paper --demo-mode paper --demo-episodes 10 --seed 1",
        "--scenario phase2 --policy",
        "--episodes 30 --seed 77",
        "usv sweep --scenario test",
        "## Generalization: layouts never trained on",
        "usv train --curriculum open-sea --seed 1 --phase-steps 3000,3000,3000",
        "| ppo-demo open-sea |",
        "| ppo-demo paper curriculum |",
        "| expert (map known) |",
        " channel |",
        " shoal |",
        " pooled |",
        "## Traffic and the rules of the road",
        "usv train --curriculum traffic --seed 1 --phase-steps 3000,3000,3000,3000,3000",
        "| ppo-demo traffic |",
        "| vo |",
        "| dwa (traffic) |",
        "| case01 |",
        "| head-on |",
        "--algo dwa --dwa-config traffic --episodes 10 --seed 1",
        "| layout | traffic policy | open-sea policy | difference (points) |",
        "--episodes 30 --seed 77 --threads 1 --set 'observation.targets.count = 4' --json",
        "## Sim to real: delays, sensors and the vessel (issue 29)",
        "| method | 0 ms | 100 ms | 200 ms | 300 ms | 400 ms | paper timing, RTK fix | paper "
        "timing, standalone fix | vessel ±15 % | vessel ±30 % |",
        "--set 'timing.lidar_delay_s = 0.4' --set 'timing.pose_delay_s = 0.4'",
        "--algo dwa --set @realism/standalone",
        "--algo dwa --set 'vessel_variation.thrust_scale = [0.7, 1.3]' --set "
        "'vessel_variation.damping_scale = [0.7, 1.3]'",
        "--set 'vessel_variation.lag_scale = [0.85, 1.15]'"}) {
    EXPECT_NE(md.find(section), std::string::npos) << section;
  }
  // the compared methods are ranked, each once
  for (const char* method :
       {"| ppo-demo |", "| ppo-demo paper recipe |", "| ppo |", "| sac |", "| dwa |"}) {
    EXPECT_NE(md.find(method), std::string::npos) << method;
  }
  // every trained method and seed, and the planner, evaluated on 10 test episodes
  EXPECT_NE(md.find("| lost | diverged |"), std::string::npos);
  const auto rows = read_csv(out + "/evaluation.csv");
  EXPECT_EQ(rows[0].back(), "diverged");
  ASSERT_EQ(rows.size(), 1u + 5u + 1u);  // five trained methods of one seed, and DWA
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][2], "10");
    EXPECT_EQ(std::stoi(rows[i][3]) + std::stoi(rows[i][4]) + std::stoi(rows[i][5]) +
                  std::stoi(rows[i][9]),
              10);
  }
  EXPECT_EQ(read_csv(out + "/noise/sweep.csv").size(), 1u + 3u * 4u);  // levels I-III x 4 noises
  for (const char* picture :
       {"curves_mean_return.svg", "curves_success_rate.svg", "lidar_curves.svg",
        "test_outcomes.svg", "trajectories_test.svg", "noise/outcomes_by_noise.svg",
        "noise/success_heatmap.svg", "generalization.svg", "traffic_outcomes.svg",
        "traffic_encounters.svg", "sim_to_real.svg"}) {
    EXPECT_NE(read_text(out + "/" + picture).find("<svg"), std::string::npos) << picture;
  }
  // the paper recipe's table: both scenarios, 30 episodes each
  for (const char* row : {"| phase2 | 1 | ", "| test | 1 | "}) {
    const std::size_t at = md.find(row);
    ASSERT_NE(at, std::string::npos) << row;
    EXPECT_NE(md.find(" / 30 ", at), std::string::npos) << row;
  }

  // --resume keeps every finished training (their commands name their folders, so the fixture's
  // own runs): only evaluations run again, into a report folder of this test's
  const ScratchDir dir;
  const std::string again_out = dir.file("report");
  const CommandResult again = usv("report --quick --seeds 1 --jobs 2 --threads 1 --resume --out " +
                                  again_out + " --runs " + USV_QUICK_REPORT_DIR + "/runs");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const std::string resumed = read_text(again_out + "/report.md");
  EXPECT_EQ(resumed.find("\nusv train "), std::string::npos);
  EXPECT_NE(resumed.find("# kept (--resume): usv train --curriculum paper"), std::string::npos);
  EXPECT_NE(resumed.find("usv eval --scenario test --policy"), std::string::npos);
  EXPECT_EQ(read_csv(again_out + "/evaluation.csv"), rows);  // the same policies and episodes
}

}  // namespace
}  // namespace usv::test

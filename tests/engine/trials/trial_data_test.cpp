// Tests engine/src/trials/trial_data.cpp: the paper's tables and the trial CSV format.
#include "support/scratch_dir.hpp"

#include "usv/error.hpp"
#include "usv/trials.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace usv {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  static const std::filesystem::path folder = test::scratch_folder("trials_test");
  const auto path = folder / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& text) {
  const std::string path = write_temp("usv_trials_test.csv", text);
  try {
    load_trial_csv(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

constexpr const char* kHeader =
    "kind,scenario,speed_mps,yaw_rate_radps,metric,actual_m,simulated_m\n";

TEST(TrialData, PaperTablesAsPrinted) {
  const TrialData d = paper_trial_data();
  ASSERT_EQ(d.braking.size(), 4u);
  EXPECT_DOUBLE_EQ(d.braking[3].speed, 1.2);
  EXPECT_DOUBLE_EQ(d.braking[3].actual, 5.71);
  ASSERT_EQ(d.turning.size(), 3u);
  EXPECT_DOUBLE_EQ(d.turning[2].yaw_rate, 0.70);
  EXPECT_DOUBLE_EQ(d.turning[0].actual[1], 5.68);
  EXPECT_DOUBLE_EQ(d.turning[1].simulated[2], 2.59);
}

TEST(TrialData, ShippedCsvEqualsThePaperTables) {
  const TrialData csv = load_trial_csv(std::string(USV_SCENARIO_DIR) + "/trials/usv100_paper.csv");
  TrialData paper = paper_trial_data();
  paper.source = csv.source;
  EXPECT_EQ(format_trial_csv(csv), format_trial_csv(paper));
}

TEST(TrialData, BadRowsNameFileLineAndColumn) {
  EXPECT_NE(error_of("kind,speed\n").find(":1: expected the header"), std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "braking,,0.3,,glide,abc,\n")
                .find(":2: actual_m: 'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "drifting,,0.3,,glide,1,\n").find(":2: kind:"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "braking,,0.3,,glide,1\n").find("expected 7 columns"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "turning,1,,0.3,advance,3,\ntop_speed,,1.5,,,,\n")
                .find("metric 'tactical_diameter' missing"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::string(kHeader) + "braking,,0.3,,glide,-1,\n").find("must not be negative"),
      std::string::npos);
  EXPECT_NE(error_of(std::string(kHeader) + "braking,,0.3,,glide,2,\n").find("top_speed row"),
            std::string::npos);
  EXPECT_NE(error_of("").find("empty file"), std::string::npos);
}

}  // namespace
}  // namespace usv

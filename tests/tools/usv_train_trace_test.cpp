// Tests `usv train --trace` (docs/learner.md#traces): trace.csv has a row per update with the
// demo samples apart, and tracing leaves the trained policy bitwise alone.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using usv::test::CommandResult;
using usv::test::usv;

std::vector<std::vector<std::string>> rows_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cells_of(line);
    for (std::string cell; std::getline(cells_of, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(UsvTrainCli, TraceLeavesThePolicyBitwiseAlone) {
  const usv::test::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  const std::string run =
      "train --curriculum paper --profile paper --demo-mode paper --phase-steps 3000,3000 "
      "--demo-episodes 10 --threads 1 --quiet --out ";
  ASSERT_EQ(usv(run + (dir / "plain").string()).exit_code, 0);
  const CommandResult traced = usv(run + (dir / "traced").string() + " --trace");
  ASSERT_EQ(traced.exit_code, 0) << traced.output;
  EXPECT_EQ(usv::test::file_bytes(dir / "plain" / "policy.usvpol"),
            usv::test::file_bytes(dir / "traced" / "policy.usvpol"));
  EXPECT_FALSE(fs::exists(dir / "plain" / "trace.csv"));

  const auto rows = rows_of(dir / "traced" / "trace.csv");
  ASSERT_EQ(rows.size(), 3u);  // the header, one update per phase
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < rows[0].size(); ++c) {
      if (rows[0][c] == name) return c;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), rows[0].size());
    EXPECT_EQ(rows[r][column("phase")], std::to_string(r - 1));
    EXPECT_EQ(rows[r][column("epochs_run")], "80");
    // 80 epochs move the policy on both kinds of sample, the demos (off-policy) further
    EXPECT_GT(std::stod(rows[r][column("kl_policy")]), 0.0);
    EXPECT_GT(std::stod(rows[r][column("kl_demo")]), 0.0);
    EXPECT_GT(std::stod(rows[r][column("ratio_max_demo")]), 1.0);
    EXPECT_LT(std::stod(rows[r][column("ratio_min_policy")]), 1.0);
    // the paper profile's fixed std, sqrt(0.1)
    EXPECT_NEAR(std::stod(rows[r][column("action_std_push")]), 0.316228, 1e-5);
    const double distance = std::stod(rows[r][column("obs_goal_distance_mean")]);
    EXPECT_GT(distance, 0.0);
    EXPECT_LE(distance, std::stod(rows[r][column("obs_goal_distance_max")]));
  }
}

}  // namespace

// Tests tools/usv: JSON output of the subcommands, --help, and errors with non-zero exits.
#include "support/usv_cli.hpp"

#include "support/scratch_dir.hpp"

#include "usv/vessel.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using usv::test::CommandResult;
using usv::test::usv;

TEST(UsvCli, ManeuverBrakingJson) {
  const CommandResult r = usv("maneuver braking --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  ASSERT_EQ(json["trials"].size(), 4u);
  for (const auto& trial : json["trials"]) {
    for (const char* key : {"speed_mps", "actual_m", "ours_m", "rel_err"}) {
      EXPECT_TRUE(trial.contains(key)) << key;
    }
    EXPECT_LT(trial["rel_err"].get<double>(), 0.06);
  }
  EXPECT_LT(json["mean_rel_err"].get<double>(), 0.0556);
}

TEST(UsvCli, ManeuverTurningJson) {
  const CommandResult r = usv("maneuver turning --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  ASSERT_EQ(json["trials"].size(), 12u);
  const char* metrics[] = {"advance", "tactical_diameter", "transfer", "steady_diameter"};
  for (int i = 0; i < 12; ++i) {
    const auto& trial = json["trials"][i];
    EXPECT_EQ(trial["scenario"].get<int>(), i / 4 + 1);
    EXPECT_EQ(trial["metric"].get<std::string>(), metrics[i % 4]);
    EXPECT_LT(trial["rel_err"].get<double>(), 0.08);
    EXPECT_TRUE(trial.contains("actual_m") && trial.contains("ours_m"));
  }
  EXPECT_LT(json["mean_rel_err"].get<double>(), 0.0477);
}

TEST(UsvCli, BenchDynamicsJson) {
  const CommandResult r =
      usv("bench dynamics --worlds 64 --threads 1 --level II --seconds 0.02 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["worlds"].get<int>(), 64);
  EXPECT_EQ(json["threads"].get<int>(), 1);
  EXPECT_EQ(json["level"].get<std::string>(), "II");
  EXPECT_GT(json["world_steps_per_s"].get<double>(), 0.0);
}

TEST(UsvCli, CalibrateWritesALoadableVesselFile) {
  const usv::test::ScratchDir scratch;
  const auto path = scratch.path() / "calibrated.toml";
  const CommandResult r = usv("calibrate --out " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("mean relative error"), std::string::npos);
  const usv::VesselSpec v = usv::load_vessel_file(path.string());
  EXPECT_EQ(v.trial_approach_speeds.size(), 3u);
}

TEST(UsvCli, EverySubcommandHasHelp) {
  for (const char* sub : {"", "maneuver", "maneuver braking", "maneuver turning", "calibrate",
                          "bench", "bench dynamics", "bench env", "bench learner", "waves",
                          "scenario", "scenario check", "train"}) {
    const CommandResult r = usv(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub;
  }
}

TEST(UsvCli, BadInputFailsWithAClearMessage) {
  CommandResult r = usv("maneuver braking --bogus");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--bogus"), std::string::npos) << r.output;

  r = usv("bench dynamics --worlds 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--worlds"), std::string::npos) << r.output;

  r = usv("bench dynamics --level IV");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("wave level 'IV'"), std::string::npos) << r.output;

  const usv::test::ScratchDir scratch;
  const auto bad = scratch.path() / "bad.toml";
  std::ifstream in(USV_DEFAULT_VESSEL);
  std::string text(std::istreambuf_iterator<char>(in), {});
  text.replace(text.find("mass_kg = 15"), 12, "mass_kg = -15");
  std::ofstream(bad) << text;
  r = usv("maneuver braking --vessel " + bad.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(bad.string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hull.mass_kg"), std::string::npos) << r.output;

  r = usv("maneuver turning --trials /nonexistent.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent.csv: cannot open"), std::string::npos) << r.output;

  r = usv("calibrate");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

}  // namespace

namespace {

TEST(UsvCli, BenchEnvJsonHasBothBackendsAndTheRatio) {
  const CommandResult r =
      usv("bench env --scenario phase1 --worlds 64 --threads 1 --steps 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  for (const char* key :
       {"scenario", "worlds", "threads", "steps_per_s", "reference_steps_per_s", "speedup"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_NEAR(json["speedup"].get<double>(),
              json["steps_per_s"].get<double>() / json["reference_steps_per_s"].get<double>(),
              1e-9);
}

TEST(UsvCli, ScenarioCheckReportsFeasibility) {
  const CommandResult r = usv("scenario check --scenario phase2 --samples 40 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["obs_dim"].get<int>(), 94);
  EXPECT_EQ(json["drums"].get<int>(), 2);
  EXPECT_GT(json["feasible_fraction"].get<double>(), 0.9);
  const CommandResult bad = usv("scenario check --scenario /nonexistent.toml");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("/nonexistent.toml: cannot open"), std::string::npos) << bad.output;
}

TEST(UsvCli, ScenarioCheckOfAGeneratorReportsRedrawsAndDrawsASheet) {
  const usv::test::ScratchDir scratch;
  const auto sheet = scratch.path() / "layouts.svg";
  const CommandResult r = usv("scenario check " + std::string(USV_SCENARIO_DIR) +
                              "/open-sea.toml --draws 60 --picture " + sheet.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_TRUE(json["generator"].get<bool>());
  EXPECT_EQ(json["samples"].get<int>(), 60);
  EXPECT_GT(json["feasible_fraction"].get<double>(), 0.9);
  EXPECT_GE(json["mean_attempts"].get<double>(), 1.0);
  EXPECT_GE(json["redrawn_fraction"].get<double>(), 0.0);
  // open sea's lines seldom stand between start and goal
  EXPECT_LT(json["detoured_fraction"].get<double>(), 0.2);
  EXPECT_GT(json["mean_obstacles"].get<double>(), 3.0);
  const std::string svg = usv::test::file_bytes(sheet.string());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST(UsvCli, BenchEnvComparesTwoScenariosInOneRun) {
  const CommandResult r =
      usv("bench env --scenario phase2 --compare " + std::string(USV_SCENARIO_DIR) +
          "/open-sea.toml --worlds 32 --threads 1 --steps 5 --repeats 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_NEAR(json["ratio"].get<double>(),
              json["compare_steps_per_s"].get<double>() / json["steps_per_s"].get<double>(), 1e-9);
}

}  // namespace

namespace {

// The shares add up to at most the wall time; the profile's shape is reported as it ran.
TEST(UsvCli, BenchTrainReportsItsSharesAndTheProfilesShape) {
  const CommandResult r =
      usv("bench train --scenario open-sea --worlds 256 --threads 1 --updates 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["worlds"].get<int>(), 256);
  EXPECT_EQ(json["threads"].get<int>(), 1);
  EXPECT_EQ(json["rollout_steps"].get<int>(), 16);
  EXPECT_EQ(json["minibatches"].get<int>(), 2);  // 256 x 16 samples in minibatches of 2,048
  EXPECT_TRUE(json["demos"].get<bool>());
  double shares = 0;
  for (const char* key : {"env_share", "inference_share", "label_share", "update_share"}) {
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
    shares += json[key].get<double>();
  }
  EXPECT_LE(shares, 1.0);
  for (const char* key : {"steps_per_s", "update_gflops", "gemm_ceiling_gflops"}) {
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  // the paper's actor and the 256-256 critic: a few MFLOP per env step; the roofline is the
  // ceiling over it, and the bf16 one is measured wherever the CPU has the instructions
  const double flops = json["flops_per_step"].get<double>();
  EXPECT_GT(flops, 1e6);
  EXPECT_LT(flops, 1e7);
  EXPECT_DOUBLE_EQ(json["roofline_steps_per_s"].get<double>(),
                   json["gemm_ceiling_gflops"].get<double>() * 1e9 / flops);
  if (__builtin_cpu_supports("avx512bf16")) {
    EXPECT_GT(json["bf16_ceiling_gflops"].get<double>(), 0.0);
    EXPECT_GT(json["bf16_roofline_steps_per_s"].get<double>(), 0.0);
  }
  const usv::test::ScratchDir scratch;
  const CommandResult sac =
      usv("train --algo sac --scenario phase1 --rollout-steps 8 --out " + scratch.file("never"));
  EXPECT_NE(sac.exit_code, 0);
  EXPECT_NE(sac.output.find("--rollout-steps is a PPO setting"), std::string::npos) << sac.output;
}

TEST(UsvCli, BenchLearnerJson) {
  const CommandResult r = usv("bench learner --profile modern --threads 1 --samples 300 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["profile"].get<std::string>(), "modern");
  EXPECT_EQ(json["threads"].get<int>(), 1);
  EXPECT_EQ(json["epochs"].get<int>(), 10);
  for (const char* key : {"update_s", "gflops", "gemm_ceiling_gflops"}) {
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  EXPECT_NE(usv("bench learner --profile fancy").exit_code, 0);
}

}  // namespace

namespace {

TEST(UsvCli, TrainWritesMetricsCsv) {
  const usv::test::ScratchDir scratch;
  const auto dir = scratch.path() / "run";
  const CommandResult r = usv(
      "train --scenario phase1 --steps 6000 --worlds 30 --seed 2 --quiet --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir / "metrics.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("env_steps,wall_s,episodes,mean_return,success_rate", 0), 0u);
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 2);  // 6000 steps / 3000 per update
  EXPECT_NE(usv("train --algo td3 --out " + dir.string()).exit_code, 0);
}

}  // namespace

namespace {

TEST(UsvCli, DemosGenerateAndCheck) {
  const usv::test::ScratchDir scratch;
  const auto file = scratch.path() / "demos.json";
  CommandResult r = usv("demos generate --scenario phase1 --episodes 4 --out " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = usv("demos check --demos " + file.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["episodes"].get<int>(), 4);
  EXPECT_EQ(json["successes"].get<int>(), 4);
  // a damaged file is refused
  std::ofstream(file) << "{\"format\": \"usv-demos\"";
  r = usv("demos check --demos " + file.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("malformed JSON"), std::string::npos) << r.output;
}

}  // namespace

namespace {

int csv_rows(const std::filesystem::path& file) {
  std::ifstream csv(file);
  std::string line;
  int rows = -1;  // the header
  while (std::getline(csv, line)) ++rows;
  return rows;
}

// A run writes its artefacts, a resume goes on from the checkpoint without repeating rows, and
// the final policy evaluates.
TEST(UsvCli, TrainResumesFromItsCheckpointAndExportsThePolicy) {
  const usv::test::ScratchDir scratch;
  const auto dir = scratch.path() / "run";
  const std::string base =
      "train --scenario phase1 --algo ppo-demo --demo-mode bc --worlds 30 "
      "--demo-episodes 4 --checkpoint-every 1 --quiet --out " +
      dir.string();
  CommandResult r = usv(base + " --steps 6000");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"metrics.csv", "checkpoint.usvckpt", "policy.usvpol", "reward_curve.svg",
                           "demos_phase1.usvdemo"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  EXPECT_EQ(csv_rows(dir / "metrics.csv"), 2);
  r = usv(base + " --steps 9000 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(csv_rows(dir / "metrics.csv"), 3);
  // other settings than the checkpoint's are refused, naming the file
  r = usv(base + " --steps 12000 --resume --seed 9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("checkpoint.usvckpt: config"), std::string::npos) << r.output;
  EXPECT_EQ(csv_rows(dir / "metrics.csv"), 3);
  r = usv("eval --scenario phase1 --episodes 10 --json --policy " +
          (dir / "policy.usvpol").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["policy_parameters"].get<int>(), 180482);
  EXPECT_EQ(json["success"].get<int>() + json["collision"].get<int>() + json["lost"].get<int>(),
            10);
  // the lidar-noise override of the sweeps: accepted in range, refused outside it
  r = usv("eval --scenario phase1 --episodes 4 --json --noise 0.5 --policy " +
          (dir / "policy.usvpol").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["episodes"].get<int>(), 4);
  EXPECT_NE(usv("eval --noise -0.1 --policy " + (dir / "policy.usvpol").string()).exit_code, 0);
  // the trajectory picture (Fig. 16)
  r = usv("eval --scenario phase1 --episodes 4 --picture-episodes 2 --picture " +
          (dir / "paths.svg").string() + " --policy " + (dir / "policy.usvpol").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(std::filesystem::file_size(dir / "paths.svg"), 1000u);
  r = usv("eval --scenario phase1 --episodes 2 --picture " + (dir / "paths.gif").string() +
          " --policy " + (dir / "policy.usvpol").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "paths.gif"));
}

// The open-sea-memory curriculum trains every phase with its last file's wide lidar, and the
// policy it writes carries that lidar into a paper scenario.
TEST(UsvCli, TheOpenSeaMemoryCurriculumTrainsWithTheWideLidar) {
  const usv::test::ScratchDir scratch;
  const auto dir = scratch.path() / "run";
  CommandResult r =
      usv("train --curriculum open-sea-memory --phase-steps 2048,2048,2048 --worlds 64 "
          "--rollout-steps 16 --demo-episodes 4 --quiet --out " +
          dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string policy = (dir / "policy.usvpol").string();
  r = usv("policy info --policy " + policy + " --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["obs_dim"].get<int>(), 4 + 5 * 60);
  r = usv("eval --scenario test --episodes 4 --json --policy " + policy, false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output)["episodes"].get<int>(), 4);
}

TEST(UsvCli, TrainRefusesBadInput) {
  const usv::test::ScratchDir scratch;
  const auto dir = scratch.path() / "run";
  const std::string out = " --quiet --out " + dir.string();
  CommandResult r = usv("train --steps 3000 --resume" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("checkpoint.usvckpt: cannot open"), std::string::npos) << r.output;
  r = usv("train --steps 3000 --profile /nonexistent/profile.toml" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/profile.toml"), std::string::npos) << r.output;
  r = usv("train --curriculum paper --demos a.usvdemo" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("2 phases"), std::string::npos) << r.output;
  EXPECT_NE(usv("train --demo-mode dagger" + out).exit_code, 0);
  // the open-sea profile's expert labels enter the bc term only, never silently dropped
  r = usv("train --curriculum open-sea --demo-mode paper" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("label_worlds (expert labels) needs --demo-mode bc"), std::string::npos)
      << r.output;
  // a policy file cannot hold the memory channel yet: refused at the start, not after training
  r = usv("train --steps 3000 --set 'observation.memory.sectors = 12'" + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("observation.memory: a policy file's contract"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "metrics.csv"));
}

}  // namespace

// Tests the bitwise claims of docs/distributed.md through the `usv` program: a trained policy is
// the same file for --threads 1 and 2, and (built with MPI) for mpirun -np 1 and 2 at the same
// global world count, shards and seed, resumed on another rank count too.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using usv::test::CommandResult;
using usv::test::usv;

// A fresh folder of its own (support/scratch_dir.hpp).
fs::path scratch(const std::string& name) {
  return usv::test::scratch_folder("distributed_" + name);
}

// Short profiles on the two code paths: the paper's full-batch update with normalised returns,
// and the modern one's minibatches, normalised advantages, observations and clipped gradients.
fs::path write_profiles(const fs::path& dir) {
  std::ofstream(dir / "short_paper.toml") << R"([ppo]
epochs = 3
minibatches = 1
gamma = 0.99
gae_lambda = 1.0
clip = 0.2
actor_learning_rate = 3e-4
critic_learning_rate = 1e-3
value_coefficient = 0.5
entropy_coefficient = 0.01
normalize_returns = true
normalize_advantages = false
normalize_observations = false
anneal_learning_rate = false
max_grad_norm = 0.0
target_kl = 0.0
bootstrap_truncation = false
bootstrap_cut = false
[rollout]
worlds = 30
steps = 100
[policy]
initial_std = 0.5
learn_std = true
)";
  std::ofstream(dir / "short_modern.toml") << R"([ppo]
epochs = 2
minibatches = 8
gamma = 0.99
gae_lambda = 0.95
clip = 0.2
actor_learning_rate = 3e-4
critic_learning_rate = 3e-4
value_coefficient = 0.5
entropy_coefficient = 0.0
normalize_returns = false
normalize_advantages = true
normalize_observations = true
anneal_learning_rate = true
max_grad_norm = 0.5
target_kl = 0.0
bootstrap_truncation = true
bootstrap_cut = true
[rollout]
worlds = 30
steps = 100
[policy]
initial_std = 0.5
learn_std = true
)";
  // the modern one with the expert labelling every third world (docs/learner.md#expert-labels),
  // its ring wrapping in the second update (2 x 1,000 labels into 1,500)
  std::ofstream(dir / "short_labels.toml")
      << usv::test::file_bytes((dir / "short_modern.toml").string()) << R"([demos]
mode = "bc"
fraction = 0.25
bc_weight = 3.0
bc_decay = 0.97
label_worlds = 10
label_capacity = 1500
)";
  std::ofstream(dir / "short_sac.toml") << R"([sac]
gamma = 0.99
tau = 0.005
batch_size = 64
buffer_size = 3000
learning_starts = 600
updates_per_step = 2
actor_learning_rate = 3e-4
critic_learning_rate = 1e-3
alpha_learning_rate = 1e-3
initial_alpha = 1.0
autotune = true
target_entropy = -2.0
log_std_min = -5.0
log_std_max = 2.0
[network]
hidden = [64, 64]
)";
  return dir;
}

// `usv train` into dir/out with `arguments`; returns the policy file's bytes.
std::string train(const std::string& launcher, const std::string& arguments, const fs::path& out,
                  int worlds = 30) {
  const std::string command = "train --scenario phase1 --seed 3 --worlds " +
                              std::to_string(worlds) + " --quiet --out " + out.string() + " " +
                              arguments;
  CommandResult r;
  if (launcher.empty()) {
    r = usv(command);
  } else {
    r = usv::test::run(launcher + " " + std::getenv("USV_BINARY_DIR") + "/usv " + command);
  }
  EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.output;
  const std::string policy = usv::test::file_bytes(out / "policy.usvpol");
  EXPECT_FALSE(policy.empty()) << out;
  return policy;
}

struct Case {
  const char* name;
  std::string arguments;
};

std::vector<Case> ppo_cases(const fs::path& dir) {
  const std::string paper = " --profile " + (dir / "short_paper.toml").string();
  const std::string modern = " --profile " + (dir / "short_modern.toml").string();
  return {
      {"paper", "--steps 6000" + paper},
      {"modern", "--steps 6000" + modern},
      {"demo_paper", "--steps 6000 --algo ppo-demo --demo-mode paper --demo-episodes 3" + paper},
      {"demo_bc", "--steps 6000 --algo ppo-demo --demo-mode bc --demo-episodes 3" + modern},
      {"demo_labels", "--steps 6000 --algo ppo-demo --demo-episodes 3 --profile " +
                          (dir / "short_labels.toml").string()}};
}

TEST(Distributed, TrainGivesTheSamePolicyForOneAndTwoThreads) {
  const fs::path dir = write_profiles(scratch("threads"));
  std::vector<Case> cases = ppo_cases(dir);
  // 9,000 steps: with 6,000 no episode of this run ends, and the reward curve refuses it
  cases.push_back(
      {"shards", "--steps 9000 --shards 3 --profile " + (dir / "short_modern.toml").string()});
  cases.push_back(
      {"sac", "--algo sac --steps 6000 --profile " + (dir / "short_sac.toml").string()});
  for (const Case& c : cases) {
    const std::string one =
        train("", c.arguments + " --threads 1", dir / (std::string(c.name) + "1"));
    const std::string two =
        train("", c.arguments + " --threads 2", dir / (std::string(c.name) + "2"));
    EXPECT_TRUE(one == two) << c.name << ": the policy differs between 1 and 2 threads";
  }
  fs::remove_all(dir);
}

TEST(Distributed, RefusesShardsTheWorldsOrRanksCannotShare) {
  const fs::path dir = scratch("refused");
  CommandResult r =
      usv("train --scenario phase1 --steps 3000 --worlds 30 --shards 4 --quiet --out " +
          (dir / "a").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("do not split into 4 equal shards"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

#ifdef USV_MPIEXEC
// root in CI: Open MPI refuses to start as root unless told
const std::string kMpirun =
    std::string("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + USV_MPIEXEC +
    " --oversubscribe -np ";

TEST(Distributed, MpiRanksTrainTheSamePolicyAsOneProcess) {
  const fs::path dir = write_profiles(scratch("mpi"));
  std::vector<Case> cases = ppo_cases(dir);
  for (const Case& c : cases) {
    const std::string arguments = c.arguments + " --shards 2 --threads 1";
    const std::string name = c.name;
    const std::string alone = train("", arguments, dir / (name + "_alone"));
    const std::string np1 = train(kMpirun + "1", arguments, dir / (name + "_np1"));
    const std::string np2 = train(kMpirun + "2", arguments, dir / (name + "_np2"));
    EXPECT_TRUE(alone == np1) << name << ": mpirun -np 1 differs from one process";
    EXPECT_TRUE(alone == np2) << name << ": mpirun -np 2 differs from one process";
  }
  // ranks on one machine add each other's partials in shared memory; with it turned off, four
  // ranks take the reduce-scatter path of separate machines and two gather whole partials:
  // still the same bits, also with two shards on each of two ranks
  const std::string arguments = cases[1].arguments + " --shards 4 --threads 1";
  const std::string alone = train("", arguments, dir / "four_alone", 32);
  EXPECT_TRUE(alone == train(kMpirun + "4", arguments, dir / "four_np4", 32)) << "-np 4";
  EXPECT_TRUE(alone == train(kMpirun + "2", arguments, dir / "four_np2", 32)) << "-np 2";
  const std::string collectives = "env USV_MPI_NO_SHARED_MEMORY=1 " + kMpirun;
  for (const char* ranks : {"2", "4"}) {
    EXPECT_TRUE(alone == train(collectives + ranks, arguments,
                               dir / (std::string("four_collectives_np") + ranks), 32))
        << "-np " << ranks << " without shared memory";
  }
  fs::remove_all(dir);
}

TEST(Distributed, MpiResumesOnAnotherRankCount) {
  const fs::path dir = write_profiles(scratch("mpi_resume"));
  const std::string arguments = "--shards 2 --threads 1 --checkpoint-every 1 --profile " +
                                (dir / "short_modern.toml").string();
  train("", "--steps 3000 " + arguments, dir / "one");
  fs::copy(dir / "one", dir / "two", fs::copy_options::recursive);
  const std::string one = train("", "--steps 6000 --resume " + arguments, dir / "one");
  const std::string two = train(kMpirun + "2", "--steps 6000 --resume " + arguments, dir / "two");
  EXPECT_TRUE(one == two) << "a run resumed on 2 ranks differs from one resumed on 1";
  EXPECT_EQ(usv::test::file_bytes(dir / "one" / "checkpoint.usvckpt").size(),
            usv::test::file_bytes(dir / "two" / "checkpoint.usvckpt").size());
  fs::remove_all(dir);
}
TEST(Distributed, MpiSweepEqualsTheOneProcessSweep) {
  const fs::path dir = scratch("mpi_sweep");
  const std::string arguments =
      " sweep --scenario phase1 --algo dwa --levels calm,II,III --noise 0,1.0 --episodes 4 "
      "--threads 1 --out ";
  const std::string bin = std::string(std::getenv("USV_BINARY_DIR")) + "/usv";
  CommandResult r = usv::test::run(bin + arguments + (dir / "one").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = usv::test::run(kMpirun + "2 " + bin + arguments + (dir / "two").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"sweep.csv", "outcomes_by_noise.svg", "success_heatmap.svg"}) {
    EXPECT_EQ(usv::test::file_bytes(dir / "one" / file), usv::test::file_bytes(dir / "two" / file))
        << file;
  }
  fs::remove_all(dir);
}

TEST(Distributed, MpiEvalEqualsTheOneProcessEval) {
  // one cell's episodes split over the ranks: the same counts, means and intervals, bit for bit
  const std::string arguments =
      " eval --scenario phase1 --algo dwa --episodes 7 --seed 5 --threads 1 --json";
  const std::string bin = std::string(std::getenv("USV_BINARY_DIR")) + "/usv";
  const CommandResult one = usv::test::run(bin + arguments);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  for (const char* ranks : {"2", "3"}) {
    const CommandResult many = usv::test::run(kMpirun + ranks + " " + bin + arguments);
    ASSERT_EQ(many.exit_code, 0) << many.output;
    EXPECT_EQ(one.output, many.output) << ranks << " ranks";
  }
  EXPECT_NE(one.output.find("\"episodes\":7"), std::string::npos) << one.output;
}

// The one-process report is the fixture quick_report's (tests/support/quick_report.cmake), which
// CTest runs before this test.
TEST(Distributed, MpiReportEqualsTheOneProcessReport) {
  // the trainings and evaluations dealt out over two ranks: every figure the same
  const fs::path one = USV_QUICK_REPORT_DIR, two = scratch("mpi_report");
  ASSERT_TRUE(fs::exists(one / "report" / "report.md")) << "run through ctest, after quick_report";
  const std::string bin = std::string(std::getenv("USV_BINARY_DIR")) + "/usv";
  const CommandResult r = usv::test::run(
      kMpirun + "2 " + bin + " report --quick --seeds 1 --jobs 1 --threads 1 --out " +
      (two / "report").string() + " --runs " + (two / "runs").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"report/evaluation.csv", "report/noise/sweep.csv",
                           "runs/ppo-1/policy.usvpol", "runs/sac-1/policy.usvpol"}) {
    const std::string bytes = usv::test::file_bytes(one / file);
    EXPECT_FALSE(bytes.empty()) << file;
    EXPECT_TRUE(bytes == usv::test::file_bytes(two / file)) << file;
  }
  const std::string md = usv::test::file_bytes(two / "report" / "report.md");
  EXPECT_NE(md.find("2 MPI ranks"), std::string::npos);
}
#endif

}  // namespace

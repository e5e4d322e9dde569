// A report section's curriculum training (report_training.hpp).
#include "report_training.hpp"

#include "report_document.hpp"

#include "usv/files.hpp"

#include <filesystem>

namespace usv::cli {

std::string CurriculumRun::command() const {
  return "train --curriculum " + curriculum + " --seed 1" +
         (phase_steps.empty() ? "" : " --phase-steps " + phase_steps) +
         (demo_episodes > 0 ? " --demo-episodes " + std::to_string(demo_episodes) : "") +
         (worlds > 0 ? " --worlds " + std::to_string(worlds) : "") + threads + " --out " + dir +
         " --quiet";
}

void train_curriculum(CommandRunner& usv, const rl::dist::Communicator& comm,
                      const CurriculumRun& run, bool resume, Progress& progress,
                      const std::string& stage) {
  const std::string train = run.command();
  if (resume && finished_before(run.dir, train)) return;
  std::error_code error;
  if (comm.root()) std::filesystem::remove_all(run.dir, error);
  comm.barrier();
  progress.begin_stage();
  usv.run_over_ranks({train}, 1, comm, [&](std::size_t done, std::size_t total) {
    progress.stage(stage, done, total);
  });
  if (comm.root()) write_file_atomic(run.dir + "/report_command.txt", train + "\n");
}

}  // namespace usv::cli

#pragma once
// One curriculum training of a usv report section (the open-sea and the traffic curriculum, seed
// 1): its command, and the run over the ranks that --resume skips when an earlier report
// finished the same command.

#include "command_runner.hpp"
#include "report_progress.hpp"
#include "usvrl/dist/communicator.hpp"

#include <string>

namespace usv::cli {

struct CurriculumRun {
  std::string curriculum;   // usv train --curriculum
  std::string dir;          // --out
  std::string phase_steps;  // --phase-steps; empty: the curriculum's own
  int demo_episodes = 0;    // 0: the curriculum's
  int worlds = 0;           // 0: the curriculum's
  std::string threads;      // " --threads T"

  /// `train --curriculum C --seed 1 ... --out DIR --quiet`.
  std::string command() const;
};

/// Trains `run` on one rank (its folder cleared first), showing `stage` in the progress line,
/// unless `resume` and the folder holds a finished run of the same command; records the command
/// in DIR/report_command.txt.
void train_curriculum(CommandRunner& usv, const rl::dist::Communicator& comm,
                      const CurriculumRun& run, bool resume, Progress& progress,
                      const std::string& stage);

}  // namespace usv::cli

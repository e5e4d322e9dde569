#pragma once
// usv report's sim-to-real section (issue 29): the open-sea policy, the paper curriculum's policy
// and DWA on `test` against the sensing delay (0-400 ms), under the paper's deployed timing
// with its boat's datasheet sensors (RTK and standalone position fix) and with the vessel drawn
// within ±15 and ±30 % of the file's, with 95 % intervals, a table and a picture.

#include "command_runner.hpp"
#include "report_generalization.hpp"
#include "report_progress.hpp"
#include "usvrl/dist/communicator.hpp"

#include <string>
#include <vector>

namespace usv::cli {

struct RealismPlan {
  std::string out;              // report folder
  std::string open_sea_policy;  // the generalization section's
  std::string paper_policy;     // ppo-demo of the paper curriculum (the report's seed 1)
  int episodes = 300;           // per method and condition
  std::string threads;          // " --threads T"
  int jobs = 2;
};

struct RealismSection {
  std::vector<std::string> methods, conditions;  // in table order
  std::vector<LayoutOutcome> outcomes;           // layout: the condition
  std::string picture;                           // file name in the report folder
  int episodes = 0;
};

/// Evaluates every method in every condition; every rank takes its share of the commands,
/// every rank returns the section.
RealismSection run_realism(CommandRunner& usv, const rl::dist::Communicator& comm,
                           const RealismPlan& plan, Progress& progress);

/// The section of report.md.
std::string realism_markdown(const RealismSection& section);

}  // namespace usv::cli

#pragma once
// usv report's generalization section (issue 13): the open-sea curriculum's policy beside the
// paper curriculum's, DWA and the scripted expert (map known), on `test` and on every held-out
// layout of scenarios/eval/, with 95 % intervals, a table and a picture.

#include "command_runner.hpp"
#include "report_progress.hpp"
#include "usvplot/chart.hpp"
#include "usvrl/dist/communicator.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace usv::cli {

struct GeneralizationPlan {
  std::string runs, out;     // run folder (the open-sea training) and report folder
  std::string paper_policy;  // ppo-demo of the paper curriculum (the report's seed 1)
  std::string phase_steps;   // --phase-steps of the open-sea curriculum; empty: its own
  int episodes = 300;        // per method and layout
  int demo_episodes = 0;     // 0: the curriculum's
  int worlds = 0;            // 0: the open-sea profile's
  std::string threads;       // " --threads T"
  int jobs = 2;
  bool resume = false;
};

/// One method on one layout: counts of a `usv eval --json` or `usv demos generate --json`.
struct LayoutOutcome {
  std::string method, layout;
  int episodes = 0, success = 0, collision = 0, lost = 0;
};

struct GeneralizationSection {
  std::vector<std::string> methods, layouts;  // in table order; layouts[0] is "test"
  std::vector<LayoutOutcome> outcomes;
  double open_sea_train_seconds = 0;
  std::string picture;  // file name in the report folder
  int episodes = 0;
};

/// A table cell: success with its 95 % Wilson interval, then (collisions / lost).
std::string success_cell(const LayoutOutcome& o);

/// Bars of the success of each outcome with its 95 % Wilson interval, in order.
plot::BarSeries success_bars(const std::string& label, const plot::Color& color,
                             const std::vector<LayoutOutcome>& outcomes);

/// `test` and the held-out layouts of scenarios/eval/ (its README), by name: (name, scenario).
std::vector<std::pair<std::string, std::string>> static_layouts();

/// The outcomes of `method` in `s`, in layout order.
std::vector<LayoutOutcome> outcomes_of(const GeneralizationSection& s, const std::string& method);

/// Trains the open-sea curriculum (seed 1) and evaluates every method on every layout; every
/// rank takes its share of the commands, every rank returns the section.
GeneralizationSection run_generalization(CommandRunner& usv, const rl::dist::Communicator& comm,
                                         const GeneralizationPlan& plan, Progress& progress);

/// The section of report.md.
std::string generalization_markdown(const GeneralizationSection& section);

}  // namespace usv::cli

// usv report's generalization section (report_generalization.hpp).
#include "report_generalization.hpp"

#include "report_document.hpp"
#include "report_training.hpp"
#include "usvplot/chart.hpp"
#include "usvplot/curves.hpp"
#include "usvrl/eval/statistics.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace usv::cli {
namespace {

namespace fs = std::filesystem;

const char* const kOpenSea = "ppo-demo open-sea";
const char* const kPaper = "ppo-demo paper curriculum";
const char* const kDwa = "dwa";
const char* const kExpert = "expert (map known)";

LayoutOutcome outcome_of(const std::string& method, const std::string& layout,
                         const nlohmann::json& j) {
  return {method,
          layout,
          j.at("episodes").get<int>(),
          j.at("success").get<int>(),
          j.at("collision").get<int>(),
          j.at("lost").get<int>()};
}

LayoutOutcome pooled(const GeneralizationSection& s, const std::string& method) {
  LayoutOutcome p{method, "pooled"};
  for (const LayoutOutcome& o : s.outcomes) {
    if (o.method != method || o.layout == "test") continue;
    p.episodes += o.episodes;
    p.success += o.success;
    p.collision += o.collision;
    p.lost += o.lost;
  }
  return p;
}

void save_picture(const GeneralizationSection& s, const std::string& path) {
  plot::BarChart chart;
  chart.title = "Success on test and the held-out layouts, " + std::to_string(s.episodes) +
                " episodes each (95 % intervals)";
  chart.x_label = "layout";
  chart.y_label = "success (%)";
  chart.categories = s.layouts;
  chart.categories.push_back("pooled");
  chart.y_limits = {0.0, 100.0};
  const plot::Color colors[4] = {
      {0.2, 0.45, 0.75}, {0.55, 0.7, 0.9}, {0.85, 0.55, 0.2}, {0.5, 0.5, 0.5}};
  for (std::size_t m = 0; m < s.methods.size(); ++m) {
    std::vector<LayoutOutcome> row;
    for (const std::string& layout : s.layouts) {
      for (const LayoutOutcome& o : s.outcomes) {
        if (o.method == s.methods[m] && o.layout == layout) row.push_back(o);
      }
    }
    row.push_back(pooled(s, s.methods[m]));
    chart.series.push_back(success_bars(s.methods[m], colors[m % 4], row));
  }
  plot::save_chart(chart, path);
}

}  // namespace

std::string success_cell(const LayoutOutcome& o) {
  const rl::Interval ci = rl::wilson_interval(o.success, o.episodes);
  std::ostringstream c;
  c << std::fixed << std::setprecision(1) << 100.0 * o.success / o.episodes << " % ["
    << 100 * ci.low << ", " << 100 * ci.high << "] (" << o.collision << " / " << o.lost << ")";
  return c.str();
}

plot::BarSeries success_bars(const std::string& label, const plot::Color& color,
                             const std::vector<LayoutOutcome>& outcomes) {
  plot::BarSeries series;
  series.label = label;
  series.color = color;
  for (const LayoutOutcome& o : outcomes) {
    const rl::Interval ci = rl::wilson_interval(o.success, o.episodes);
    series.values.push_back(100.0 * o.success / o.episodes);
    series.lower.push_back(100 * ci.low);
    series.upper.push_back(100 * ci.high);
  }
  return series;
}

std::vector<std::pair<std::string, std::string>> static_layouts() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(USV_SCENARIO_DIR) / "eval")) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(std::string(USV_SCENARIO_DIR) + "/eval: no layouts");
  std::vector<std::pair<std::string, std::string>> layouts{{"test", "test"}};
  for (const fs::path& f : files) layouts.emplace_back(f.stem().string(), f.string());
  return layouts;
}

std::vector<LayoutOutcome> outcomes_of(const GeneralizationSection& s, const std::string& method) {
  std::vector<LayoutOutcome> out;
  for (const LayoutOutcome& o : s.outcomes) {
    if (o.method == method) out.push_back(o);
  }
  return out;
}

GeneralizationSection run_generalization(CommandRunner& usv, const rl::dist::Communicator& comm,
                                         const GeneralizationPlan& plan, Progress& progress) {
  const std::string dir = (fs::path(plan.runs) / "open-sea-1").string();
  train_curriculum(usv, comm,
                   CurriculumRun{"open-sea", dir, plan.phase_steps, plan.demo_episodes, plan.worlds,
                                 plan.threads},
                   plan.resume, progress, "open-sea training");

  GeneralizationSection s;
  s.methods = {kOpenSea, kPaper, kDwa, kExpert};
  s.episodes = plan.episodes;
  const std::vector<std::pair<std::string, std::string>> scenarios = static_layouts();
  std::vector<std::string> commands;
  std::vector<std::pair<std::string, std::string>> labels;  // method, layout of each command
  const std::string common = " --episodes " + std::to_string(plan.episodes) + " --seed 77";
  for (const auto& [layout, scenario] : scenarios) {
    s.layouts.push_back(layout);
    const std::string eval = "eval --scenario " + scenario + common + plan.threads + " --json";
    commands.push_back(eval + " --policy " + dir + "/policy.usvpol");
    commands.push_back(eval + " --policy " + plan.paper_policy);
    commands.push_back(eval + " --algo dwa");
    commands.push_back("demos generate --all-outcomes --json --scenario " + scenario + common +
                       " --out " +
                       (fs::path(plan.runs) / ("expert_" + layout + ".usvdemo")).string());
    for (const char* m : {kOpenSea, kPaper, kDwa, kExpert}) labels.emplace_back(m, layout);
  }
  progress.begin_stage();
  const std::vector<std::string> outputs =
      usv.run_over_ranks(commands, plan.jobs, comm, [&](std::size_t done, std::size_t total) {
        progress.stage("held-out evaluations", done, total);
      });
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    s.outcomes.push_back(
        outcome_of(labels[i].first, labels[i].second, nlohmann::json::parse(outputs[i])));
  }
  const plot::CsvTable metrics = plot::read_csv_table(dir + "/metrics.csv");
  s.open_sea_train_seconds = metrics.rows.back()[metrics.column("wall_s")];
  s.picture = "generalization.svg";
  if (comm.root()) save_picture(s, (fs::path(plan.out) / s.picture).string());
  return s;
}

std::string generalization_markdown(const GeneralizationSection& s) {
  std::ostringstream md;
  md << "\n## Generalization: layouts never trained on (issue 13)\n\n"
     << "Success with its 95 % Wilson interval, then (collisions / lost), " << s.episodes
     << " episodes per method and layout, evaluation seed 77. `test` is the paper's test "
     << "scenario; the others are the held-out layouts of scenarios/eval/ (its README); "
     << "\"pooled\" adds the held-out layouts. The open-sea curriculum (seed 1) trained for "
     << std::fixed << std::setprecision(0) << s.open_sea_train_seconds
     << " s; the paper curriculum's policy is ppo-demo seed 1.\n\n| method |";
  for (const std::string& layout : s.layouts) md << " " << layout << " |";
  md << " pooled |\n| --- |";
  for (std::size_t i = 0; i <= s.layouts.size(); ++i) md << " --- |";
  md << "\n";
  for (const std::string& m : s.methods) {
    md << "| " << m << " |";
    for (const std::string& layout : s.layouts) {
      for (const LayoutOutcome& o : s.outcomes) {
        if (o.method == m && o.layout == layout) md << " " << success_cell(o) << " |";
      }
    }
    md << " " << success_cell(pooled(s, m)) << " |\n";
  }
  md << "\n![success on the held-out layouts](" << s.picture << ")\n";
  return md.str();
}

}  // namespace usv::cli

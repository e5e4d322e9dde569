// usv report's sim-to-real section (report_realism.hpp).
#include "report_realism.hpp"

#include "usvplot/chart.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <sstream>
#include <utility>

namespace usv::cli {
namespace {

namespace fs = std::filesystem;

// Sensing delays of the whole observation [ms], then the two overlays (scenarios/realism/).
const int kDelaysMs[] = {0, 100, 200, 300, 400};
const std::pair<const char*, const char*> kOverlays[] = {
    {"paper timing, RTK fix", "@realism/rtk"},
    {"paper timing, standalone fix", "@realism/standalone"}};

// Vessel spreads [%]: every [vessel_variation] factor drawn per episode within 1 +- the spread.
const int kSpreadsPercent[] = {15, 30};
const char* const kFactors[] = {"thrust_scale", "damping_scale", "mass_scale", "nozzle_scale",
                                "lag_scale"};

std::string delay_condition(int ms) { return std::to_string(ms) + " ms"; }

std::string spread_condition(int percent) { return "vessel ±" + std::to_string(percent) + " %"; }

std::string spread_overrides(int percent) {
  std::ostringstream range;
  range << std::setprecision(3) << "[" << 1 - percent / 100.0 << ", " << 1 + percent / 100.0 << "]";
  std::string lines;
  for (const char* factor : kFactors) {
    lines += " --set 'vessel_variation." + std::string(factor) + " = " + range.str() + "'";
  }
  return lines;
}

std::string delay_overrides(int ms) {
  if (ms == 0) return "";
  std::ostringstream s;
  s << std::setprecision(3) << ms / 1000.0;
  return " --set 'timing.lidar_delay_s = " + s.str() + "' --set 'timing.pose_delay_s = " + s.str() +
         "'";
}

void save_picture(const RealismSection& s, const std::string& path) {
  plot::BarChart chart;
  chart.title = "Success on test against the deployed boat's delays, sensors and vessel, " +
                std::to_string(s.episodes) + " episodes each (95 % intervals)";
  chart.x_label =
      "sensing delay; the paper's timing with its boat's sensors; the vessel's factors drawn";
  chart.y_label = "success (%)";
  chart.categories = s.conditions;
  chart.y_limits = {0.0, 100.0};
  const plot::Color colors[3] = {{0.2, 0.45, 0.75}, {0.55, 0.7, 0.9}, {0.85, 0.55, 0.2}};
  for (std::size_t m = 0; m < s.methods.size(); ++m) {
    std::vector<LayoutOutcome> row;
    for (const std::string& condition : s.conditions) {
      for (const LayoutOutcome& o : s.outcomes) {
        if (o.method == s.methods[m] && o.layout == condition) row.push_back(o);
      }
    }
    chart.series.push_back(success_bars(s.methods[m], colors[m % 3], row));
  }
  plot::save_chart(chart, path);
}

}  // namespace

RealismSection run_realism(CommandRunner& usv, const rl::dist::Communicator& comm,
                           const RealismPlan& plan, Progress& progress) {
  RealismSection s;
  s.episodes = plan.episodes;
  const std::vector<std::pair<std::string, std::string>> methods = {
      {"ppo-demo open-sea", " --policy " + plan.open_sea_policy},
      {"ppo-demo paper curriculum", " --policy " + plan.paper_policy},
      {"dwa", " --algo dwa"}};
  for (const int ms : kDelaysMs) s.conditions.push_back(delay_condition(ms));
  for (const auto& [name, overlay] : kOverlays) s.conditions.push_back(name);
  for (const int percent : kSpreadsPercent) s.conditions.push_back(spread_condition(percent));
  const std::string eval = "eval --scenario test --episodes " + std::to_string(plan.episodes) +
                           " --seed 77" + plan.threads + " --json";
  std::vector<std::string> commands;
  std::vector<std::pair<std::string, std::string>> labels;  // method, condition of each command
  for (const auto& [method, option] : methods) {
    s.methods.push_back(method);
    for (const int ms : kDelaysMs) {
      commands.push_back(eval + option + delay_overrides(ms));
      labels.emplace_back(method, delay_condition(ms));
    }
    for (const auto& [name, overlay] : kOverlays) {
      commands.push_back(eval + option + " --set " + overlay);
      labels.emplace_back(method, name);
    }
    for (const int percent : kSpreadsPercent) {
      commands.push_back(eval + option + spread_overrides(percent));
      labels.emplace_back(method, spread_condition(percent));
    }
  }
  progress.begin_stage();
  const std::vector<std::string> outputs =
      usv.run_over_ranks(commands, plan.jobs, comm, [&](std::size_t done, std::size_t total) {
        progress.stage("sim-to-real evaluations", done, total);
      });
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const nlohmann::json j = nlohmann::json::parse(outputs[i]);
    s.outcomes.push_back({labels[i].first, labels[i].second, j.at("episodes").get<int>(),
                          j.at("success").get<int>(), j.at("collision").get<int>(),
                          j.at("lost").get<int>()});
  }
  s.picture = "sim_to_real.svg";
  if (comm.root()) save_picture(s, (fs::path(plan.out) / s.picture).string());
  return s;
}

std::string realism_markdown(const RealismSection& s) {
  std::ostringstream md;
  md << "\n## Sim to real: delays, sensors and the vessel (issue 29)\n\n"
     << "Success on `test` with its 95 % Wilson interval, then (collisions / lost), " << s.episodes
     << " episodes per method and condition, evaluation seed 77. A sensing delay makes the "
     << "ranges and the pose that old (`--set 'timing.lidar_delay_s = D' --set "
     << "'timing.pose_delay_s = D'`); the two `paper timing` columns are the paper's deployed "
        "timing "
     << "(128 ms sensing, 25 ms inference) with its boat's datasheet sensors and an RTK or a "
     << "standalone position fix (`--set @realism/rtk`, `--set @realism/standalone`; "
     << "docs/environment.md#sensors); under `vessel ±S %` every factor of the vessel (thrust, "
     << "damping, mass, nozzle, jet lag) is drawn per episode within 1 ± S "
     << "(`--set 'vessel_variation.thrust_scale = [0.85, 1.15]'` and so on; "
     << "docs/environment.md#vessel-variation).\n\n| method |";
  for (const std::string& c : s.conditions) md << " " << c << " |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < s.conditions.size(); ++i) md << " --- |";
  md << "\n";
  for (const std::string& m : s.methods) {
    md << "| " << m << " |";
    for (const std::string& c : s.conditions) {
      for (const LayoutOutcome& o : s.outcomes) {
        if (o.method == m && o.layout == c) md << " " << success_cell(o) << " |";
      }
    }
    md << "\n";
  }
  md << "\n![success against the delays, sensors and vessel](" << s.picture << ")\n";
  return md.str();
}

}  // namespace usv::cli

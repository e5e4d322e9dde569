// usv report's traffic section (report_traffic.hpp).
#include "report_traffic.hpp"

#include "report_training.hpp"
#include "usvplot/chart.hpp"
#include "usvplot/curves.hpp"
#include "usvrl/eval/statistics.hpp"

#include "usv/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace usv::cli {
namespace {

namespace fs = std::filesystem;

const char* const kTrafficPolicy = "ppo-demo traffic";
const char* const kOpenSea = "ppo-demo open-sea";
const char* const kVo = "vo";
const char* const kDwa = "dwa (traffic)";
const char* const kExpert = "expert";
const char* const kSingles[] = {"head-on", "crossing-give-way", "crossing-stand-on", "overtaking",
                                "overtaken"};

struct File {
  std::string name, path;
  bool imazu;
};

// The Imazu cases (scenarios/traffic/imazu/README.md) by name, then the single encounters.
std::vector<File> traffic_files(bool quick) {
  const fs::path dir = fs::path(USV_SCENARIO_DIR) / "traffic";
  std::vector<File> files;
  for (const auto& entry : fs::directory_iterator(dir / "imazu")) {
    if (entry.path().extension() == ".toml") {
      files.push_back({entry.path().stem().string(), entry.path().string(), true});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const File& a, const File& b) { return a.name < b.name; });
  if (files.empty()) throw InputError((dir / "imazu").string() + ": no Imazu cases");
  if (quick) files = {files.front(), files.back()};
  for (const char* single : kSingles) {
    files.push_back({single, (dir / (std::string(single) + ".toml")).string(), false});
    if (quick) break;
  }
  return files;
}

TrafficOutcome outcome_of(const std::string& method, const File& f, const nlohmann::json& j) {
  TrafficOutcome o{method, f.name, f.imazu};
  o.episodes = j.at("episodes").get<int>();
  o.success = j.at("success").get<int>();
  o.collision = j.at("collision").get<int>();
  o.lost = j.at("lost").get<int>();
  o.vessel_collisions = j.at("collision_by_kind").value("vessel", 0);
  if (j.contains("encounters")) {
    o.encounters = j["encounters"].at("total").get<int>();
    o.compliant = j["encounters"].at("compliant").get<int>();
  }
  return o;
}

// A method's outcomes over the Imazu cases (imazu) or the single encounters, summed.
TrafficOutcome pooled(const TrafficSection& s, const std::string& method, bool imazu) {
  TrafficOutcome p{method, imazu ? "Imazu" : "single", imazu};
  for (const TrafficOutcome& o : s.outcomes) {
    if (o.method != method || o.imazu != imazu) continue;
    p.episodes += o.episodes;
    p.success += o.success;
    p.collision += o.collision;
    p.lost += o.lost;
    p.vessel_collisions += o.vessel_collisions;
    p.encounters += o.encounters;
    p.compliant += o.compliant;
  }
  return p;
}

std::string rate(int count, int total) {
  std::ostringstream c;
  c << std::fixed << std::setprecision(1) << (total > 0 ? 100.0 * count / total : 0.0) << " %";
  return c.str();
}

std::string with_interval(int count, int total) {
  const rl::Interval ci = rl::wilson_interval(count, total);
  std::ostringstream c;
  c << rate(count, total) << std::fixed << std::setprecision(1) << " [" << 100 * ci.low << ", "
    << 100 * ci.high << "]";
  return c.str();
}

void save_bars(const TrafficSection& s, const std::string& path) {
  plot::BarChart chart;
  chart.title = "Traffic: success and COLREG compliance, " + std::to_string(s.episodes) +
                " episodes per method and file (95 % intervals)";
  chart.x_label = "method";
  chart.y_label = "%";
  chart.categories = s.methods;
  chart.y_limits = {0.0, 100.0};
  const auto series_of = [&](const std::string& label, plot::Color color, auto&& count) {
    plot::BarSeries series;
    series.label = label;
    series.color = color;
    for (const std::string& m : s.methods) {
      const auto [k, n] = count(m);
      const rl::Interval ci = rl::wilson_interval(k, n);
      series.values.push_back(n > 0 ? 100.0 * k / n : 0.0);
      series.lower.push_back(100 * ci.low);
      series.upper.push_back(100 * ci.high);
    }
    chart.series.push_back(series);
  };
  series_of("Imazu success", {0.2, 0.45, 0.75}, [&](const std::string& m) {
    const TrafficOutcome p = pooled(s, m, true);
    return std::pair{p.success, p.episodes};
  });
  series_of("single-encounter success", {0.55, 0.7, 0.9}, [&](const std::string& m) {
    const TrafficOutcome p = pooled(s, m, false);
    return std::pair{p.success, p.episodes};
  });
  series_of("Imazu encounters compliant", {0.85, 0.55, 0.2}, [&](const std::string& m) {
    const TrafficOutcome p = pooled(s, m, true);
    return std::pair{p.compliant, p.encounters};
  });
  plot::save_chart(chart, path);
}

}  // namespace

TrafficSection run_traffic(CommandRunner& usv, const rl::dist::Communicator& comm,
                           const TrafficPlan& plan, Progress& progress) {
  const std::string dir = (fs::path(plan.runs) / "traffic-1").string();
  train_curriculum(usv, comm,
                   CurriculumRun{"traffic", dir, plan.phase_steps, plan.demo_episodes, plan.worlds,
                                 plan.threads},
                   plan.resume, progress, "traffic training");

  TrafficSection s;
  s.methods = {kTrafficPolicy, kOpenSea, kVo, kDwa, kExpert};
  s.episodes = plan.episodes;
  const std::string policy = dir + "/policy.usvpol";
  const std::string common =
      " --episodes " + std::to_string(plan.episodes) + " --seed 1" + plan.threads + " --json";
  const std::vector<File> files = traffic_files(plan.quick);
  std::vector<std::string> commands;
  std::vector<std::pair<std::string, File>> labels;  // method, file of each command
  for (const File& f : files) {
    s.files.push_back(f.name);
    const std::string eval = "eval --scenario " + f.path;
    commands.push_back(eval + " --policy " + policy + common);
    commands.push_back(eval + " --policy " + plan.open_sea_policy + common);
    commands.push_back(eval + " --algo vo" + common);
    commands.push_back(eval + " --algo dwa --dwa-config traffic" + common);
    commands.push_back(eval + " --algo expert" + common);
    for (const std::string& m : s.methods) labels.emplace_back(m, f);
  }
  // static water, as the generalization section measures the open-sea policy there; the channel
  // is added to files without traffic (empty there: the policy reads what it was trained on)
  std::vector<std::pair<std::string, std::string>> layouts = static_layouts();
  if (plan.quick) layouts.resize(1);  // test alone, as the quick traffic files are three
  for (const auto& [layout, scenario] : layouts) {
    commands.push_back("eval --scenario " + scenario + " --policy " + policy + " --episodes " +
                       std::to_string(plan.static_episodes) + " --seed 77" + plan.threads +
                       " --set 'observation.targets.count = 4' --json");
  }
  const File& shown = files.size() > 12 ? files[12] : files.front();  // Imazu case 13: three ships
  s.encounters = "traffic_encounters.svg";
  commands.push_back("eval --scenario " + shown.path + " --policy " + policy +
                     " --episodes 4 --seed 1" + plan.threads + " --picture " +
                     (fs::path(plan.out) / s.encounters).string() + " --picture-episodes 4");
  progress.begin_stage();
  const std::vector<std::string> outputs =
      usv.run_over_ranks(commands, plan.jobs, comm, [&](std::size_t done, std::size_t total) {
        progress.stage("traffic evaluations", done, total);
      });
  for (std::size_t i = 0; i < labels.size(); ++i) {
    s.outcomes.push_back(
        outcome_of(labels[i].first, labels[i].second, nlohmann::json::parse(outputs[i])));
  }
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    const nlohmann::json j = nlohmann::json::parse(outputs[labels.size() + i]);
    s.traffic_static.push_back({kTrafficPolicy, layouts[i].first, j.at("episodes").get<int>(),
                                j.at("success").get<int>(), j.at("collision").get<int>(),
                                j.at("lost").get<int>()});
  }
  s.open_sea_static = plan.open_sea_static;
  const plot::CsvTable metrics = plot::read_csv_table(dir + "/metrics.csv");
  s.train_seconds = metrics.rows.back()[metrics.column("wall_s")];
  s.bars = "traffic_outcomes.svg";
  if (comm.root()) save_bars(s, (fs::path(plan.out) / s.bars).string());
  return s;
}

std::string traffic_markdown(const TrafficSection& s) {
  std::ostringstream md;
  md << "\n## Traffic and the rules of the road (issue 27)\n\n"
     << "Every method on the Imazu cases and the single encounters of scenarios/traffic/ "
     << "(docs/traffic.md), " << s.episodes
     << " episodes per method and file, evaluation seed 1. Success with its 95 % Wilson "
     << "interval, pooled over the files; collisions (with vessels); compliant: the share of "
     << "encounters without a COLREG violation flag (docs/colregs.md). The traffic curriculum "
     << "(seed 1) trained for " << std::fixed << std::setprecision(0) << s.train_seconds
     << " s; the open-sea policy is the generalization section's.\n\n"
     << "| method | Imazu success | worst case | collisions (vessels) | compliant | single "
        "encounters | collisions (vessels) | compliant |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const std::string& m : s.methods) {
    const TrafficOutcome imazu = pooled(s, m, true), single = pooled(s, m, false);
    const TrafficOutcome* worst = nullptr;
    for (const TrafficOutcome& o : s.outcomes) {
      if (o.method != m || !o.imazu) continue;
      if (worst == nullptr || o.success * worst->episodes < worst->success * o.episodes) worst = &o;
    }
    const std::string worst_case =
        worst == nullptr ? "-" : worst->file + " " + rate(worst->success, worst->episodes);
    md << "| " << m << " | " << with_interval(imazu.success, imazu.episodes) << " | " << worst_case
       << " | " << imazu.collision << " (" << imazu.vessel_collisions << ") | "
       << rate(imazu.compliant, imazu.encounters) << " | "
       << with_interval(single.success, single.episodes) << " | " << single.collision << " ("
       << single.vessel_collisions << ") | " << rate(single.compliant, single.encounters) << " |\n";
  }
  md << "\nSuccess by file (collisions):\n\n| file |";
  for (const std::string& m : s.methods) md << " " << m << " |";
  md << "\n| --- |";
  for (std::size_t i = 0; i < s.methods.size(); ++i) md << " --- |";
  md << "\n";
  for (const std::string& f : s.files) {
    md << "| " << f << " |";
    for (const std::string& m : s.methods) {
      for (const TrafficOutcome& o : s.outcomes) {
        if (o.method == m && o.file == f) {
          md << " " << rate(o.success, o.episodes) << " (" << o.collision << ") |";
        }
      }
    }
    md << "\n";
  }
  md << "\nStatic water (test and scenarios/eval/, seed 77, the target channel added and empty): "
     << "the traffic policy beside the open-sea policy of the generalization section, success "
     << "with its 95 % interval.\n\n| layout | traffic policy | open-sea policy | difference "
        "(points) |\n| --- | --- | --- | --- |\n";
  for (const LayoutOutcome& t : s.traffic_static) {
    const auto open_sea =
        std::find_if(s.open_sea_static.begin(), s.open_sea_static.end(),
                     [&](const LayoutOutcome& o) { return o.layout == t.layout; });
    md << "| " << t.layout << " | " << with_interval(t.success, t.episodes) << " | ";
    if (open_sea == s.open_sea_static.end()) {
      md << "- | - |\n";
      continue;
    }
    md << with_interval(open_sea->success, open_sea->episodes) << " | " << std::showpos
       << std::setprecision(1)
       << 100.0 * t.success / t.episodes - 100.0 * open_sea->success / open_sea->episodes
       << std::noshowpos << " |\n";
  }
  md << "\n![traffic outcomes](" << s.bars << ")\n\n![the traffic policy's encounters]("
     << s.encounters << ")\n";
  return md.str();
}

}  // namespace usv::cli

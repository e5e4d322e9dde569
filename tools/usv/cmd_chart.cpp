// usv chart check | generate: validate a chart and count its obstacles (optionally plan its
// missions and draw it); write the harbour or a random chart (docs/chart-format.md).
#include "chart_picture.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "usvrl/nav/global_planner.hpp"

#include "usv/chart.hpp"
#include "usv/chart_generator.hpp"
#include "usv/toml_fields.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {
namespace {

struct CheckOptions {
  std::string file;
  std::string picture;
  bool plan = false;
  double cell = 1.0;
  bool json = false;
};

void run_check(const CheckOptions& o) {
  const ChartSpec chart = load_chart_file(o.file);
  const ChartCounts n = count_obstacles(chart.obstacles);
  nlohmann::json charted = nlohmann::json::object(), uncharted = nlohmann::json::object();
  for (int k = 0; k < kChartKinds; ++k) {
    const char* name = chart_kind_name(static_cast<ChartKind>(k));
    if (n.charted[k] > 0) charted[name] = n.charted[k];
    if (n.uncharted[k] > 0) uncharted[name] = n.uncharted[k];
  }
  nlohmann::json report = {{"chart", o.file},
                           {"name", chart.name},
                           {"area_m", {chart.width, chart.height}},
                           {"charted", n.total_charted()},
                           {"uncharted", n.total_uncharted()},
                           {"charted_by_kind", charted},
                           {"uncharted_by_kind", uncharted},
                           {"missions", chart.missions.size()},
                           {"uncharted_random", chart.uncharted_random.has_value()}};
  // the missions' planned paths, on a grid of --cell
  std::vector<std::vector<polygon::Point>> paths;
  if (o.plan) {
    rl::nav::GridSettings settings;
    settings.cell = o.cell;
    const rl::nav::OccupancyGrid grid(chart, settings);
    rl::nav::GlobalPlanner planner(grid);
    nlohmann::json plans = nlohmann::json::array();
    for (const ChartMission& m : chart.missions) {
      const rl::nav::Plan p = planner.plan(m.start_x, m.start_y, m.goal_x, m.goal_y);
      plans.push_back({{"status", rl::nav::plan_status_name(p.status)},
                       {"length_m", p.length},
                       {"waypoints", p.waypoints.size()},
                       {"message", p.message}});
      if (p.found()) paths.push_back(p.waypoints);
    }
    report["plans"] = plans;
  }
  if (!o.picture.empty()) save_chart_picture(chart, paths, o.picture);
  if (o.json) {
    print_json(report);
    return;
  }
  std::printf("%s (%s): %.0f x %.0f m, %d charted and %d uncharted obstacles, %zu missions%s\n",
              chart.name.c_str(), o.file.c_str(), chart.width, chart.height, n.total_charted(),
              n.total_uncharted(), chart.missions.size(),
              chart.uncharted_random ? ", [uncharted_random]" : "");
  for (const char* which : {"charted", "uncharted"}) {
    std::printf("  %s:", which);
    for (const auto& [kind, count] : report[std::string(which) + "_by_kind"].items()) {
      std::printf(" %s %d", kind.c_str(), count.get<int>());
    }
    std::printf("\n");
  }
  if (o.plan) {
    for (const auto& p : report["plans"]) {
      std::printf("  mission: %s, %.1f m, %d waypoints %s\n",
                  p["status"].get<std::string>().c_str(), p["length_m"].get<double>(),
                  p["waypoints"].get<int>(), p["message"].get<std::string>().c_str());
    }
  }
  if (!o.picture.empty()) std::printf("picture: %s\n", o.picture.c_str());
}

}  // namespace

void add_chart_command(CLI::App& app) {
  CLI::App* chart = app.add_subcommand("chart", "charts: kilometre maps (docs/chart-format.md)");
  chart->require_subcommand(1);
  auto check = std::make_shared<CheckOptions>();
  CLI::App* c = chart->add_subcommand("check", "validate a chart; count its obstacles by kind");
  c->add_option("file", check->file, "chart file")->required();
  c->add_option("--picture", check->picture, "draw the chart (.svg or .png)");
  c->add_flag("--plan", check->plan, "plan the file's missions (and draw the paths)");
  c->add_option("--cell", check->cell, "planning grid cell [m] with --plan")
      ->check(CLI::Range(0.05, 100.0))
      ->capture_default_str();
  c->add_flag("--json", check->json, "print JSON");
  c->callback([check] { run_check(*check); });

  struct GenerateOptions {
    bool harbour = false;
    RandomChartSettings random;
    long long seed = -1;  // the harbour's 14 or the random chart's 1 when not given
    std::string out;
  };
  auto gen = std::make_shared<GenerateOptions>();
  CLI::App* g = chart->add_subcommand(
      "generate", "write the shipped harbour (--harbour) or a random chart of a size and density");
  g->add_flag("--harbour", gen->harbour, "the harbour of scenarios/maps/harbour.toml");
  g->add_option("--size", gen->random.size, "side of the square area [m]")->capture_default_str();
  g->add_option("--density", gen->random.density, "obstacles per km^2")->capture_default_str();
  g->add_option("--uncharted", gen->random.uncharted_share, "share of the obstacles uncharted")
      ->capture_default_str();
  g->add_option("--spacing", gen->random.spacing, "water kept between obstacles [m]")
      ->capture_default_str();
  g->add_option("--seed", gen->seed, "seed (default: 14 for the harbour, 1 for random charts)")
      ->check(CLI::NonNegativeNumber);
  g->add_option("--out", gen->out, "chart file to write")->required();
  g->callback([gen] {
    const auto t0 = std::chrono::steady_clock::now();
    RandomChartSettings random = gen->random;
    if (gen->seed >= 0) random.seed = static_cast<std::uint64_t>(gen->seed);
    const ChartSpec chart = gen->harbour ? generate_harbour_chart(gen->seed >= 0 ? random.seed : 14)
                                         : generate_random_chart(random);
    const std::string text = write_chart(chart);
    parse_chart(text, gen->out);  // what is written must read back
    write_text_file_atomic(gen->out, text);
    const ChartCounts n = count_obstacles(chart.obstacles);
    std::printf("%s: %s, %.0f x %.0f m, %d charted and %d uncharted obstacles (%.2f s)\n",
                gen->out.c_str(), chart.name.c_str(), chart.width, chart.height, n.total_charted(),
                n.total_uncharted(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}

}  // namespace usv::cli

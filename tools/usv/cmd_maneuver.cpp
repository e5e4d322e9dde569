// usv maneuver braking|turning: the validation trials of Sec. 2.3 against Tables 1 and 2.
#include "cli_support.hpp"
#include "commands.hpp"

#include "usv/error.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace usv::cli {

nlohmann::json braking_report(const Model& model, const TrialData& data) {
  nlohmann::json trials = nlohmann::json::array();
  double sum = 0, paper_sum = 0;
  int paper_count = 0;
  for (const BrakingReference& b : data.braking) {
    const BrakingResult r = run_braking(model, b.speed);
    const double error = relative_error(r.glide, b.actual);
    sum += std::fabs(error);
    nlohmann::json row = {{"speed_mps", b.speed},    {"actual_m", b.actual},
                          {"ours_m", r.glide},       {"rel_err", std::fabs(error)},
                          {"signed_rel_err", error}, {"stop_time_s", r.time}};
    if (b.simulated > 0) {
      row["paper_simulated_m"] = b.simulated;
      paper_sum += std::fabs(relative_error(b.simulated, b.actual));
      ++paper_count;
    }
    trials.push_back(row);
  }
  nlohmann::json report = {{"trials", trials},
                           {"mean_rel_err", data.braking.empty() ? 0.0 : sum / data.braking.size()},
                           {"source", data.source}};
  if (paper_count > 0) report["paper_mean_rel_err"] = paper_sum / paper_count;
  return report;
}

nlohmann::json turning_report(const Model& model, const TrialData& data,
                              const std::vector<double>& approach_speeds) {
  nlohmann::json trials = nlohmann::json::array();
  nlohmann::json commands = nlohmann::json::array();
  double sum = 0, paper_sum = 0;
  int count = 0, paper_count = 0;
  for (std::size_t t = 0; t < data.turning.size(); ++t) {
    const TurningReference& ref = data.turning[t];
    const TurningResult r = run_turning(model, approach_speeds[t], ref.yaw_rate);
    commands.push_back({{"scenario", ref.scenario},
                        {"approach_speed_mps", r.approach_speed},
                        {"push", r.push},
                        {"turn", r.turn},
                        {"target_yaw_rate_radps", ref.yaw_rate},
                        {"yaw_rate_radps", r.yaw_rate},
                        {"steady_speed_mps", r.speed}});
    for (int m = 0; m < 4; ++m) {
      const double ours = r.metric[m];
      const double error = std::isfinite(ours) ? relative_error(ours, ref.actual[m]) : 1.0;
      sum += std::fabs(error);
      ++count;
      nlohmann::json row = {
          {"scenario", ref.scenario},
          {"metric", kTurningMetrics[m]},
          {"actual_m", ref.actual[m]},
          {"ours_m", std::isfinite(ours) ? nlohmann::json(ours) : nlohmann::json()},
          {"rel_err", std::fabs(error)},
          {"signed_rel_err", error}};
      if (ref.simulated[m] > 0) {
        row["paper_simulated_m"] = ref.simulated[m];
        paper_sum += std::fabs(relative_error(ref.simulated[m], ref.actual[m]));
        ++paper_count;
      }
      trials.push_back(row);
    }
  }
  nlohmann::json report = {{"trials", trials},
                           {"mean_rel_err", count == 0 ? 0.0 : sum / count},
                           {"commands", commands},
                           {"source", data.source}};
  if (paper_count > 0) report["paper_mean_rel_err"] = paper_sum / paper_count;
  return report;
}

namespace {

std::string paper_cell(const nlohmann::json& row) {
  if (!row.contains("paper_simulated_m")) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", row["paper_simulated_m"].get<double>());
  return text;
}

void print_mean(const nlohmann::json& report) {
  std::printf("mean relative error: ours %.2f %%", 100 * report["mean_rel_err"].get<double>());
  if (report.contains("paper_mean_rel_err")) {
    std::printf(", paper's simulator %.2f %%", 100 * report["paper_mean_rel_err"].get<double>());
  }
  std::printf("\n");
}

}  // namespace

void print_braking_table(const nlohmann::json& report) {
  std::printf("Emergency braking (Table 1), reference: %s\n",
              report["source"].get<std::string>().c_str());
  std::printf("%10s %12s %13s %9s %9s\n", "speed m/s", "actual m", "paper sim m", "ours m",
              "rel err");
  for (const auto& row : report["trials"]) {
    std::printf("%10.2f %12.2f %13s %9.3f %8.2f%%\n", row["speed_mps"].get<double>(),
                row["actual_m"].get<double>(), paper_cell(row).c_str(), row["ours_m"].get<double>(),
                100 * row["signed_rel_err"].get<double>());
  }
  print_mean(report);
}

void print_turning_table(const nlohmann::json& report) {
  std::printf("Turning circle (Table 2), reference: %s\n",
              report["source"].get<std::string>().c_str());
  std::printf("%8s %18s %10s %13s %9s %9s\n", "scenario", "metric", "actual m", "paper sim m",
              "ours m", "rel err");
  for (const auto& row : report["trials"]) {
    const bool finished = !row["ours_m"].is_null();
    std::printf("%8d %18s %10.2f %13s %9.3f %8.2f%%\n", row["scenario"].get<int>(),
                row["metric"].get<std::string>().c_str(), row["actual_m"].get<double>(),
                paper_cell(row).c_str(), finished ? row["ours_m"].get<double>() : NAN,
                100 * row["signed_rel_err"].get<double>());
  }
  std::printf("commands: ");
  for (const auto& c : report["commands"]) {
    std::printf("[%d] approach %.3f m/s, push %.3f, turn %.3f -> r %.3f rad/s at %.3f m/s  ",
                c["scenario"].get<int>(), c["approach_speed_mps"].get<double>(),
                c["push"].get<double>(), c["turn"].get<double>(), c["yaw_rate_radps"].get<double>(),
                c["steady_speed_mps"].get<double>());
  }
  std::printf("\n");
  print_mean(report);
}

void add_maneuver_command(CLI::App& app) {
  CLI::App* maneuver = app.add_subcommand("maneuver", "validation trials of Sec. 2.3");
  maneuver->require_subcommand(1);
  struct Options {
    std::string vessel = USV_DEFAULT_VESSEL;
    std::string trials = "paper";
    std::vector<double> approach_speeds;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  const auto common = [options](CLI::App* sub) {
    sub->add_option("--vessel", options->vessel, "vessel parameter file")->capture_default_str();
    sub->add_option("--trials", options->trials,
                    "reference data: 'paper' (Tables 1, 2) or a trial CSV (docs/maneuvering.md)")
        ->capture_default_str();
    sub->add_flag("--json", options->json, "print JSON instead of a table");
  };

  CLI::App* braking = maneuver->add_subcommand(
      "braking", "emergency braking: glide distance after the thrust is cut (Table 1)");
  common(braking);
  braking->callback([options] {
    const Model model = calm_model(load_vessel_file(options->vessel));
    const nlohmann::json report = braking_report(model, load_trials(options->trials));
    options->json ? print_json(report) : print_braking_table(report);
  });

  CLI::App* turning = maneuver->add_subcommand(
      "turning", "turning circle: advance, tactical diameter, transfer, steady diameter (Table 2)");
  common(turning);
  turning
      ->add_option("--approach-speed", options->approach_speeds,
                   "approach speed per turning trial [m/s] (default: the vessel file's "
                   "[trials] turning_approach_speeds_mps)")
      ->check(CLI::Range(0.05, 5.0));
  turning->callback([options] {
    const VesselSpec vessel = load_vessel_file(options->vessel);
    const TrialData data = load_trials(options->trials);
    std::vector<double> speeds = options->approach_speeds;
    if (speeds.empty()) speeds = vessel.trial_approach_speeds;
    if (speeds.size() != data.turning.size()) {
      throw InputError(options->vessel +
                       ": trials.turning_approach_speeds_mps: " + std::to_string(speeds.size()) +
                       " approach speeds for " + std::to_string(data.turning.size()) +
                       " turning trials (run `usv calibrate` or pass --approach-speed)");
    }
    const nlohmann::json report = turning_report(calm_model(vessel), data, speeds);
    options->json ? print_json(report) : print_turning_table(report);
  });
}

}  // namespace usv::cli

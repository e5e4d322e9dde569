#include "cli_support.hpp"

#include <cstdio>

namespace usv::cli {

TrialData load_trials(const std::string& path) {
  return path == "paper" ? paper_trial_data() : load_trial_csv(path);
}

Model calm_model(const VesselSpec& vessel) { return compile_model(vessel, WaterSpec{}); }

void print_json(const nlohmann::json& value) { std::printf("%s\n", value.dump(2).c_str()); }

void print_outcome_header(const char* counted) {
  std::printf("%-10s %9s %8s   %s\n", "outcome", counted, "share", "95 % CI (Wilson)");
}

void print_outcome_row(const char* outcome, int count, int total, const rl::Interval& ci) {
  std::printf("%-10s %9d %7.1f %%   [%.1f, %.1f] %%\n", outcome, count,
              100 * count / static_cast<double>(total), 100 * ci.low, 100 * ci.high);
}

}  // namespace usv::cli

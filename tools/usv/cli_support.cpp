#include "cli_support.hpp"

#include <cstdio>

namespace usv::cli {

TrialData load_trials(const std::string& path) {
  return path == "paper" ? paper_trial_data() : load_trial_csv(path);
}

Model calm_model(const VesselSpec& vessel) { return compile_model(vessel, WaterSpec{}); }

void print_json(const nlohmann::json& value) { std::printf("%s\n", value.dump(2).c_str()); }

}  // namespace usv::cli

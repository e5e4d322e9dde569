// Short names of shipped files: scenarios and the files of the scenario folder's subfolders
// (usv/scenario.hpp).
#include "usv/scenario.hpp"

#include <filesystem>
#include <string>

namespace usv {

std::string resolve_scenario_path(const std::string& name_or_path) {
  if (name_or_path.ends_with(".toml") || std::filesystem::exists(name_or_path)) {
    return name_or_path;
  }
  return std::string(USV_SCENARIO_DIR) + "/" + name_or_path + ".toml";
}

std::string resolve_shipped_path(const std::string& folder, const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".toml")) {
    return name_or_path;
  }
  return std::string(USV_SCENARIO_DIR) + "/" + folder + "/" + name_or_path + ".toml";
}

}  // namespace usv

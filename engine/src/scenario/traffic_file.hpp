#pragma once
// Reading a scenario's [traffic] section (traffic_file.cpp,
// docs/scenario-format.md#traffic-optional).

#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"
#include "usv/traffic.hpp"

namespace usv::detail {

/// The traffic of scenario `s` (its arena and fixed obstacles already read); throws InputError
/// naming file, line and key for a bad key, a vessel that starts inside an obstacle, waypoints
/// outside the arena or times that do not increase.
TrafficSpec read_traffic(TomlFields t, const ScenarioSpec& s, const std::string& base_dir);

}  // namespace usv::detail

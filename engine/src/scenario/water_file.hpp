#pragma once
// Reading a [water] table (water_file.cpp): scenario files and charts share it
// (docs/scenario-format.md#water, docs/chart-format.md#water).

#include "usv/toml_fields.hpp"
#include "usv/water.hpp"

namespace usv::detail {

/// Fills `water` from the table and returns its wave level preset (0 calm, 1-3 Levels I-III);
/// throws InputError naming file, line and key.
int read_water(TomlFields t, WaterSpec& water);

}  // namespace usv::detail

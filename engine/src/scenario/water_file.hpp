#pragma once
// Reading a [water] table (water_file.cpp), which scenario files and charts share
// (docs/scenario-format.md#water-required, docs/chart-format.md#water-optional-calm-when-absent).

#include "usv/toml_fields.hpp"
#include "usv/water.hpp"

namespace usv::detail {

/// Fills `water` from the table and returns its wave level preset (0 calm, 1-3 Levels I-III);
/// throws InputError naming file, line and key.
int read_water(TomlFields t, WaterSpec& water);

}  // namespace usv::detail

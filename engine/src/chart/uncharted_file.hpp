#pragma once
// Reading a chart's [uncharted_random] section (uncharted_file.cpp).

#include "usv/chart.hpp"
#include "usv/toml_fields.hpp"

namespace usv::detail {

/// Throws InputError naming file, line and key.
UnchartedRandomSpec read_uncharted_random(TomlFields t);

}  // namespace usv::detail

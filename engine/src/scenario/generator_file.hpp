#pragma once
// Reading a scenario's [generator] section (generator_file.cpp).

#include "usv/generator.hpp"
#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

namespace usv::detail {

/// The generator of scenario `s` (its arena, episode and fixed obstacles already read); throws
/// InputError naming file, line and key.
GeneratorSpec read_generator(TomlFields t, const ScenarioSpec& s);

}  // namespace usv::detail

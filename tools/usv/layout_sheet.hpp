#pragma once
// The sheet of `usv scenario check --picture`: sample layouts of a scenario's resets, one
// top-down panel each, with the arena, the obstacles by kind, the start and the goal.

#include "usv/env.hpp"

#include <string>
#include <vector>

namespace usv::cli {

/// Writes the sheet (.svg or .png, atomically); InputError on a bad path or extension.
void save_layout_sheet(const ScenarioSpec& scenario,
                       const std::vector<BatchEnv::WorldLayout>& layouts, const std::string& path);

}  // namespace usv::cli

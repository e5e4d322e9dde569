#pragma once
// usv navigate's output: the table and the JSON object of one controller's run, and the
// comparison of the three controllers on the same missions (docs/navigation.md#output).

#include "usvrl/nav/mission_runner.hpp"
#include "usvrl/nav/navigation_summary.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace usv::cli {

/// One controller's figures; the key order is the documented one.
nlohmann::ordered_json navigation_json(const rl::nav::NavigationSummary& s,
                                       const rl::nav::NavigationRun& run);

/// Prints one controller's table.
void print_navigation_table(const rl::nav::NavigationSummary& s, const rl::nav::NavigationRun& run,
                            double seconds);

/// Missions where `pursuit` hit an uncharted obstacle and `policy` arrived.
int uncharted_collisions_avoided(const rl::nav::NavigationRun& pursuit,
                                 const rl::nav::NavigationRun& policy);

}  // namespace usv::cli

#pragma once
// The COLREG figures of an evaluation (usvrl/eval/encounters.hpp) as usv eval prints them: the
// `encounters` object of --json (docs/cli.md#policies-and-evaluation) and the table's lines.

#include "usvrl/eval/encounters.hpp"

#include <nlohmann/json.hpp>

namespace usv::cli {

nlohmann::ordered_json encounters_json(const rl::EncounterSummary& s);

/// The lines of the plain table.
void print_encounters(const rl::EncounterSummary& s);

}  // namespace usv::cli

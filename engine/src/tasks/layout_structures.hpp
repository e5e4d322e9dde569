#pragma once
// Structures laid across the course once the start and goal are drawn, whose way through lies
// out of a 10 m lidar's view: fences with their gaps at opposite ends, U-shaped traps open toward
// the start, and marinas of rows with staggered gaps (docs/scenario-format.md#generator-optional).

#include "tasks/layout_writer.hpp"
#include "tasks/resets.hpp"

#include "usv/generator.hpp"

namespace usv::detail {

/// Whether `g` lays any fences, traps or marinas.
bool has_course_structures(const GeneratorSpec& g);

/// Appends `g`'s fences, traps and marinas, in that order, for the course of `e` in the w x h
/// arena [m]; false when the start or goal is not where a structure needs it (on either side of
/// every fence and row, beyond a trap's mouth), and the layout is to be redrawn.
bool add_course_structures(Rng& rng, SlotWriter& out, const GeneratorSpec& g, const EpisodeStart& e,
                           double w, double h);

}  // namespace usv::detail

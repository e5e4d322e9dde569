#pragma once
// Placing generated obstacles (placement.cpp): random maps, the harbour and the per-mission
// uncharted draws keep water between what they place.

#include "usv/chart.hpp"
#include "usv/rng.hpp"

#include <vector>

namespace usv::detail {

/// Radius [m] of the circle about (x, y) that holds the obstacle (polygons: about their
/// vertex mean).
double bound_radius(const ChartObstacle& o);

/// Whether `o` keeps `clearance` [m] from every obstacle of `placed` (conservatively: by the
/// enclosing circle of the smaller one).
bool keeps_clear(const ChartObstacle& o, const std::vector<ChartObstacle>& placed,
                 double clearance);

/// A star-shaped polygon about (x, y): `count` vertices at evenly spread angles jittered by a
/// third of their spacing, at radii in [0.6, 1] x `radius`; simple by construction,
/// counter-clockwise, vertices rounded to centimetres.
std::vector<polygon::Point> star_polygon(Rng& rng, double x, double y, double radius, int count);

/// Sorts by kind, keeping the order within a kind (the order files are written and read in).
void sort_by_kind(std::vector<ChartObstacle>& obstacles);

/// `value` rounded to centimetres, so that generated files read cleanly.
double centimetres(double value);

}  // namespace usv::detail

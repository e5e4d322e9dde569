#pragma once
/// @file chart_generator.hpp
/// Charts written by code: random maps of a given size and density, and the shipped harbour
/// (scenarios/maps/harbour.toml, `usv chart generate`). Both are pure functions of their
/// settings and seed (the counter-based RNG of usv/rng.hpp), so a file is regenerated bit for
/// bit.

#include "usv/chart.hpp"

#include <cstdint>

namespace usv {

/// A random map: islands (random star-shaped polygons), reefs, piers and pontoons, moorings and
/// buoys, and a share of uncharted drums, buoys and boats, each placed uniformly and kept
/// `spacing` clear of the others.
struct RandomChartSettings {
  double size = 1000;             // [m] side of the square area
  double density = 500;           // [obstacles per km^2], all kinds
  double uncharted_share = 0.15;  // [-] of the obstacles, left off the chart
  double spacing = 3.0;           // [m] water kept between obstacles
  std::uint64_t seed = 1;
};

/// Throws InputError for settings out of range (size [1000, 1e5], density [0, 1e5],
/// share [0, 1], spacing [0, 100]).
ChartSpec generate_random_chart(const RandomChartSettings& settings);

/// The harbour of scenarios/maps/harbour.toml, 1200 m x 1000 m: a coastline with a quay, two
/// breakwater arms and their entrance, piers with finger pontoons, three mooring fields, a
/// buoyed channel to the open sea, islands with reefs, a swimming-area line; uncharted drums,
/// unlisted buoys and boats at moorings; an [uncharted_random] set and four missions. `seed`
/// places the uncharted obstacles.
ChartSpec generate_harbour_chart(std::uint64_t seed = 14);

}  // namespace usv

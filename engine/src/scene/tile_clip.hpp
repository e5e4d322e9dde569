#pragma once
// Convex pieces cut into tiles (tile_clip.cpp): a coastline's convex decomposition holds slivers
// hundreds of metres long, whose bounding circles would make them candidates of every query on
// the chart; cut along a square tiling, every piece is small and a boat meets only the tiles near
// it.

#include "usv/polygon.hpp"

#include <vector>

namespace usv::detail {

/// The parts of the convex counter-clockwise `piece` inside each tile [i t, (i + 1) t) x
/// [j t, (j + 1) t) it overlaps (Sutherland-Hodgman clipping, which keeps a convex polygon
/// convex), each counter-clockwise; parts below 1e-6 m^2 (a tile touched at an edge or a corner)
/// and repeated vertices are dropped.
std::vector<std::vector<polygon::Point>> clip_to_tiles(const std::vector<polygon::Point>& piece,
                                                       double tile);

}  // namespace usv::detail

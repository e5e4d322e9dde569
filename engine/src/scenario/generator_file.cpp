// The [generator] section of a scenario file (docs/scenario-format.md#generator-optional): every
// range is one number or [min, max] with min <= max, every count within the world's obstacle
// capacity.
#include "scenario/generator_file.hpp"

#include "usv/error.hpp"
#include "usv/model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace usv::detail {
namespace {

std::optional<Range> optional_range(TomlFields& t, std::string_view key, double lo, double hi,
                                    double unit = 1.0) {
  if (!t.has(key)) {
    t.range_or(key, {0, 0}, lo, hi);  // marks the key as known
    return std::nullopt;
  }
  return read_range(t, key, {}, lo, hi, unit);
}

CountRange count(TomlFields& t, std::string_view key, CountRange fallback, int hi) {
  const auto [a, b] = t.integer_range_or(key, {fallback.min, fallback.max}, 0, hi);
  return CountRange{static_cast<int>(a), static_cast<int>(b)};
}

// Sizes of cylinders (buoys, drums, moored objects) or of reefs, in the file's ranges.
void read_sizes(TomlFields& t, ObstacleKind kind, PieceSpec& p, double max_radius) {
  if (kind == ObstacleKind::kReef) {
    p.length = read_range(t, "length_m", p.length, 0.05, 100.0);
    p.width = read_range(t, "width_m", p.width, 0.05, 100.0);
    p.height = read_range(t, "height_m", Range{0.05, 0.05}, 0.0, 1.0);
  } else {
    p.radius = read_range(t, "radius_m", p.radius, 0.02, max_radius);
    p.height = read_range(t, "height_m", p.height, 0.01, 20.0);
  }
}

void read_piece(TomlFields t, ObstacleKind kind, PieceSpec& p, double max_radius) {
  p.count = count(t, "count", p.count, kMaxWorldObstacles);
  read_sizes(t, kind, p, max_radius);
  t.finish();
}

void read_line_keys(TomlFields& t, LineSpec& l) {
  l.count = count(t, "count", l.count, kMaxWorldObstacles);
  l.buoys = count(t, "buoys", l.buoys, kMaxWorldObstacles);
  l.gaps = count(t, "gaps", l.gaps, 16);
  l.spacing = read_range(t, "spacing_m", l.spacing, 0.1, 100.0);
  l.gap = read_range(t, "gap_m", l.gap, 0.1, 100.0);
  l.radius = read_range(t, "radius_m", l.radius, 0.02, 2.5);
  l.height = read_range(t, "height_m", l.height, 0.01, 20.0);
  if (l.buoys.min < 1 && l.count.max > 0) t.fail("buoys", "a line needs at least 1 buoy");
}

void read_lines(TomlFields t, LineSpec& l) {
  read_line_keys(t, l);
  t.finish();
}

// Where a structure crosses the course and its most turn from square to it.
void read_placement(TomlFields& t, Range& at, double& skew) {
  at = read_range(t, "at", at, 0.0, 1.0);
  skew = t.number_or("skew_deg", skew / kDegree, 0.0, 90.0) * kDegree;
}

void read_barriers(TomlFields t, BarrierSpec& b) {
  read_line_keys(t, b.line);
  read_placement(t, b.at, b.skew);
  t.finish();
}

void read_buoy_sizes(TomlFields& t, Range& spacing, Range& radius, Range& height) {
  spacing = read_range(t, "spacing_m", spacing, 0.1, 100.0);
  radius = read_range(t, "radius_m", radius, 0.02, 2.5);
  height = read_range(t, "height_m", height, 0.01, 20.0);
}

void read_fences(TomlFields t, FenceSpec& f) {
  f.count = count(t, "count", f.count, kMaxWorldObstacles);
  f.separation = read_range(t, "separation_m", f.separation, 0.5, 100.0);
  f.gap = read_range(t, "gap_m", f.gap, 0.1, 100.0);
  f.inset = read_range(t, "inset_m", f.inset, 0.0, 100.0);
  read_buoy_sizes(t, f.spacing, f.radius, f.height);
  read_placement(t, f.at, f.skew);
  t.finish();
}

void read_traps(TomlFields t, TrapSpec& p) {
  p.count = count(t, "count", p.count, kMaxWorldObstacles);
  p.width = read_range(t, "width_m", p.width, 0.5, 100.0);
  p.arm = read_range(t, "arm_m", p.arm, 0.1, 100.0);
  p.offset = read_range(t, "offset_m", p.offset, -100.0, 100.0);
  read_buoy_sizes(t, p.spacing, p.radius, p.height);
  read_placement(t, p.at, p.skew);
  t.finish();
}

void read_rows(TomlFields t, RowSpec& r) {
  r.count = count(t, "count", r.count, kMaxWorldObstacles);
  const auto [lo, hi] = t.integer_range_or("rows", {r.rows.min, r.rows.max}, 1, 16);
  r.rows = CountRange{static_cast<int>(lo), static_cast<int>(hi)};
  r.row_spacing = read_range(t, "row_spacing_m", r.row_spacing, 0.5, 100.0);
  r.gap = read_range(t, "gap_m", r.gap, 0.1, 100.0);
  r.offset = read_range(t, "offset_m", r.offset, 0.0, 100.0);
  read_buoy_sizes(t, r.spacing, r.radius, r.height);
  read_placement(t, r.at, r.skew);
  t.finish();
}

void read_group(TomlFields t, ObstacleKind kind, GroupSpec& g) {
  g.count = count(t, "count", g.count, kMaxWorldObstacles);
  g.members = count(t, "members", g.members, kMaxWorldObstacles);
  g.spread = read_range(t, "spread_m", g.spread, 0.0, 100.0);
  read_sizes(t, kind, g.piece, 2.5);
  t.finish();
}

}  // namespace

Range read_range(TomlFields& t, std::string_view key, Range fallback, double lo, double hi,
                 double unit) {
  const auto [a, b] = t.range_or(key, {fallback.min / unit, fallback.max / unit}, lo, hi);
  return Range{a * unit, b * unit};
}

GeneratorSpec read_generator(TomlFields t, const ScenarioSpec& s) {
  GeneratorSpec g;
  // the solvability grid of the largest arena is per-thread scratch: 200 m keeps it near 13 MB
  g.arena_width = read_range(t, "arena_width_m", Range{s.arena_width, s.arena_width}, 1.0, 200.0);
  g.arena_height =
      read_range(t, "arena_height_m", Range{s.arena_height, s.arena_height}, 1.0, 200.0);
  if (std::max(s.arena_width, s.arena_height) > 200.0) {
    t.fail("arena_width_m",
           "a generator's arenas, the file's [arena] among them, are at most 200 m");
  }
  if (t.has("wave_level")) {
    g.wave_level = count(t, "wave_level", {}, 3);
  } else {
    count(t, "wave_level", {}, 3);
  }
  g.wave_direction = optional_range(t, "wave_direction_deg", -360.0, 360.0, kDegree);
  g.current_speed = optional_range(t, "current_speed_mps", 0.0, 5.0);
  g.current_direction = optional_range(t, "current_direction_deg", -360.0, 360.0, kDegree);
  g.wind_speed = optional_range(t, "wind_speed_mps", 0.0, 40.0);
  g.wind_direction = optional_range(t, "wind_direction_deg", -360.0, 360.0, kDegree);
  g.noise_variance = optional_range(t, "noise_variance_m2", 0.0, 100.0);
  g.attempts = static_cast<int>(t.integer_or("attempts", g.attempts, 1, 1000));
  if (t.has_table("buoys")) read_piece(t.table("buoys"), ObstacleKind::kBuoy, g.buoys, 20.0);
  if (t.has_table("drums")) read_piece(t.table("drums"), ObstacleKind::kDrum, g.drums, 20.0);
  if (t.has_table("reefs")) read_piece(t.table("reefs"), ObstacleKind::kReef, g.reefs, 20.0);
  g.moored.radius = Range{1.0, 1.0};
  g.moored.height = Range{1.0, 1.0};
  if (t.has_table("moored")) read_piece(t.table("moored"), ObstacleKind::kBuoy, g.moored, 2.5);
  if (t.has_table("lines")) read_lines(t.table("lines"), g.lines);
  if (t.has_table("barriers")) read_barriers(t.table("barriers"), g.barriers);
  if (t.has_table("fences")) read_fences(t.table("fences"), g.fences);
  if (t.has_table("traps")) read_traps(t.table("traps"), g.traps);
  if (t.has_table("rows")) read_rows(t.table("rows"), g.rows);
  if (t.has_table("clusters")) read_group(t.table("clusters"), ObstacleKind::kBuoy, g.clusters);
  if (t.has_table("reef_fields")) {
    read_group(t.table("reef_fields"), ObstacleKind::kReef, g.reef_fields);
  }
  const int total = g.capacity() + static_cast<int>(s.obstacles.size());
  if (total > kMaxWorldObstacles) {
    t.fail("buoys", "the generator's maxima and the file's obstacles make " +
                        std::to_string(total) + " obstacles per world, more than the capacity " +
                        std::to_string(kMaxWorldObstacles));
  }
  const double margin = 2 * s.episode.margin;
  if (margin >= std::min(g.arena_width.min, g.arena_height.min)) {
    t.fail("arena_width_m", "the smallest arena leaves no room inside episode.margin_m");
  }
  t.finish();
  return g;
}

}  // namespace usv::detail

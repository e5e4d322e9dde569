// The [uncharted_random] section of a chart (docs/chart-format.md#uncharted_random-optional):
// counts and sizes as one number or a range [min, max], as in scenario generators.
#include "chart/uncharted_file.hpp"

#include <string>
#include <tuple>

namespace usv::detail {
namespace {

constexpr long long kMaxCount = 100000;
// Each placement try checks every obstacle of the file: so many tries of a mission's draw take
// seconds on a large chart, and a full one would try each obstacle `attempts` times.
constexpr long long kMaxTries = 10000000;

void read_count(TomlFields& t, UnchartedPieceSpec& p) {
  const auto [lo, hi] = t.integer_range_or("count", {0, 0}, 0, kMaxCount);
  p.count_min = static_cast<int>(lo);
  p.count_max = static_cast<int>(hi);
}

void read_height(TomlFields& t, UnchartedPieceSpec& p, std::pair<double, double> fallback) {
  std::tie(p.height_min, p.height_max) = t.range_or("height_m", fallback, 0.01, 20.0);
}

UnchartedPieceSpec read_cylinders(TomlFields t, std::pair<double, double> radius,
                                  std::pair<double, double> height) {
  UnchartedPieceSpec p;
  read_count(t, p);
  std::tie(p.size_min, p.size_max) = t.range_or("radius_m", radius, 0.02, 20.0);
  read_height(t, p, height);
  t.finish();
  return p;
}

UnchartedPieceSpec read_boxes(TomlFields t) {
  UnchartedPieceSpec p;
  read_count(t, p);
  std::tie(p.size_min, p.size_max) = t.range_or("length_m", {3.0, 8.0}, 0.05, 100.0);
  std::tie(p.width_min, p.width_max) = t.range_or("width_m", {1.2, 2.8}, 0.05, 100.0);
  read_height(t, p, {0.5, 1.5});
  t.finish();
  return p;
}

}  // namespace

UnchartedRandomSpec read_uncharted_random(TomlFields t) {
  UnchartedRandomSpec u;
  u.clearance = t.number_or("clearance_m", u.clearance, 0.0, 100.0);
  u.attempts = static_cast<int>(t.integer_or("attempts", u.attempts, 1, 10000));
  // the defaults are the scenario files' drum and buoy sizes, and a dinghy to a small yacht
  if (t.has("drums")) u.drums = read_cylinders(t.table("drums"), {0.25, 0.35}, {0.3, 0.6});
  if (t.has("buoys")) u.buoys = read_cylinders(t.table("buoys"), {0.2, 0.5}, {0.3, 1.0});
  if (t.has("boats")) u.boats = read_boxes(t.table("boats"));
  const long long most =
      static_cast<long long>(u.drums.count_max) + u.buoys.count_max + u.boats.count_max;
  if (most * u.attempts > kMaxTries) {
    t.fail("attempts", std::to_string(most) + " obstacles at most x " + std::to_string(u.attempts) +
                           " tries each is over " + std::to_string(kMaxTries) +
                           " placement tries: lower a count or attempts");
  }
  t.finish();
  return u;
}

}  // namespace usv::detail

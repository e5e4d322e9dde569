// DWA settings files (scenarios/dwa/*.toml, docs/dwa.md#settings).
#include "usvrl/planners/dwa.hpp"

#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

namespace usv::rl {

DwaSettings load_dwa_file(const std::string& path) {
  const toml::table root = parse_toml(read_text_file(path), path);
  TomlFields top(root, path, "");
  DwaSettings s;
  {
    TomlFields t = top.table("weights");
    DwaWeights& w = s.weights;
    w.heading = t.number("heading", 0.0, 1000.0);
    w.clearance = t.number("clearance", 0.0, 1000.0);
    w.speed = t.number("speed", 0.0, 1000.0);
    w.progress = t.number("progress", 0.0, 1000.0);
    w.smoothness = t.number("smoothness", 0.0, 1000.0);
    t.finish();
  }
  {
    TomlFields t = top.table("window");
    s.push_samples = static_cast<int>(t.integer("push_samples", 1, 64));
    s.turn_samples = static_cast<int>(t.integer("turn_samples", 1, 64));
    s.push_step = t.number("push_step", 0.0, 1.0);
    s.turn_step = t.number("turn_step", 0.0, 2.0);
    s.min_push = t.number("min_push", 0.0, 1.0);
    t.finish();
  }
  {
    TomlFields t = top.table("rollout");
    s.horizon = t.number("horizon_s", 0.1, 60.0);
    t.finish();
  }
  {
    TomlFields t = top.table("safety");
    s.margin = t.number("margin_m", 0.0, 10.0);
    s.clearance_cap = t.number("clearance_cap_m", 0.01, 100.0);
    s.goal_margin = t.number("goal_margin_m", 0.0, 10.0);
    s.free_water = t.number("free_water", 0.0, 1.0);
    s.points_per_sector = static_cast<int>(t.integer("points_per_sector", 1, 16));
    t.finish();
  }
  // optional, so that files written before it plan as they did (predict off); when present,
  // every key is required like the rest
  if (top.has_table("traffic")) {
    TomlFields t = top.table("traffic");
    if (!t.has("predict")) t.fail("predict", "missing (required true or false)");
    s.traffic.predict = t.boolean_or("predict", false);
    s.traffic.range = t.number("range_m", 0.1, 1000.0);
    s.traffic.margin = t.number("margin_m", 0.0, 10.0);
    t.finish();
  }
  top.finish();
  return s;
}

std::string resolve_dwa_path(const std::string& name_or_path) {
  return resolve_shipped_path("dwa", name_or_path);
}

}  // namespace usv::rl

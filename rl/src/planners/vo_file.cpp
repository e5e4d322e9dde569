// VO settings files (scenarios/vo/*.toml, docs/vo.md#settings).
#include "usvrl/planners/vo.hpp"

#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

namespace usv::rl {
namespace {

bool required_boolean(TomlFields& t, std::string_view key) {
  if (!t.has(key)) t.fail(key, "missing (required true or false)");
  return t.boolean_or(key, false);
}

}  // namespace

VoSettings load_vo_file(const std::string& path) {
  const toml::table root = parse_toml(read_text_file(path), path);
  TomlFields top(root, path, "");
  VoSettings s;
  {
    TomlFields t = top.table("candidates");
    s.cruise_speed = t.number("cruise_speed_mps", 0.05, 10.0);
    s.heading_span = t.number("heading_span_deg", 0.0, 180.0) * kDegree;
    s.heading_step = t.number("heading_step_deg", 0.1, 90.0) * kDegree;
    s.speed_samples = static_cast<int>(t.integer("speed_samples", 1, 32));
    s.min_speed = t.number("min_speed_mps", 0.0, 10.0);
    s.max_speed = t.number("max_speed_mps", 0.0, 10.0);
    s.speed_weight = t.number("speed_weight", 0.0, 5.0);
    s.change_weight = t.number("change_weight", 0.0, 5.0);
    if (s.min_speed > s.max_speed) t.fail("min_speed_mps", "must be at most max_speed_mps");
    t.finish();
  }
  {
    TomlFields t = top.table("traffic");
    s.range = t.number("range_m", 0.0, 1000.0);
    s.horizon = t.number("horizon_s", 0.1, 600.0);
    s.margin = t.number("margin_m", 0.0, 100.0);
    s.stand_on_horizon = t.number("stand_on_horizon_s", 0.1, 600.0);
    s.stand_on_margin = t.number("stand_on_margin_m", 0.0, 100.0);
    s.stand_on_wait = t.number("stand_on_wait_s", 0.0, 600.0);
    s.give_way_turn = t.number("give_way_turn_deg", 0.0, 180.0) * kDegree;
    s.detection_range = t.number("detection_range_m", 0.0, 1000.0);
    s.risk_dcpa = t.number("risk_dcpa_m", 0.0, 1000.0);
    s.risk_tcpa = t.number("risk_tcpa_s", 0.0, 3600.0);
    s.pass_margin = t.number("pass_margin_m", 0.0, 100.0);
    s.apparent_turn = t.number("apparent_turn_deg", 0.0, 90.0) * kDegree;
    s.apparent_hold = t.number("apparent_hold_s", 0.0, 600.0);
    s.colregs = required_boolean(t, "colregs");
    t.finish();
  }
  {
    TomlFields t = top.table("static");
    s.static_horizon = t.number("horizon_s", 0.1, 60.0);
    s.static_margin = t.number("margin_m", 0.0, 10.0);
    s.free_water = t.number("free_water", 0.0, 1.0);
    s.points_per_sector = static_cast<int>(t.integer("points_per_sector", 1, 16));
    t.finish();
  }
  {
    TomlFields t = top.table("helm");
    s.heading_gain = t.number("heading_gain", 0.0, 100.0);
    s.yaw_damping = t.number("yaw_damping", 0.0, 100.0);
    s.speed_gain = t.number("speed_gain", 0.0, 100.0);
    s.min_push = t.number("min_push", 0.0, 1.0);
    t.finish();
  }
  top.finish();
  return s;
}

std::string resolve_vo_path(const std::string& name_or_path) {
  return resolve_shipped_path("vo", name_or_path);
}

}  // namespace usv::rl

// Scenario files: docs/scenario-format.md. Every key is checked for type and range, unknown keys
// are refused, and the combination is checked (start clear of obstacles, goal ranges).
#include "scenario/generator_file.hpp"
#include "scenario/realism_file.hpp"
#include "scenario/traffic_file.hpp"
#include "scenario/water_file.hpp"

#include "usv/chart_scenario.hpp"
#include "usv/error.hpp"
#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

namespace usv {
namespace {

constexpr double kFar = 1e5;  // [m] coordinate bound

ObstacleSpec read_obstacle(TomlFields t, ObstacleKind kind) {
  ObstacleSpec o;
  o.kind = kind;
  o.x = t.number("x_m", -kFar, kFar);
  o.y = t.number("y_m", -kFar, kFar);
  if (kind == ObstacleKind::kReef) {
    o.length = t.number("length_m", 0.05, 100.0);
    o.width = t.number("width_m", 0.05, 100.0);
    o.yaw = t.number_or("yaw_deg", 0.0, -360.0, 360.0) * kDegree;
    o.height = t.number("height_m", 0.0, 1.0);
  } else {
    o.radius = t.number("radius_m", 0.02, 20.0);
    o.height = t.number("height_m", 0.01, 20.0);
  }
  t.finish();
  return o;
}

void read_lidar(TomlFields t, LidarSpec& l) {
  l.ring_elevations = t.number_list("rings_deg", -60.0, 60.0);
  for (double& e : l.ring_elevations) e *= kDegree;
  if (l.ring_elevations.size() > 16) t.fail("rings_deg", "at most 16 rings");
  l.fan = t.number("fan_deg", 6.0, 360.0) * kDegree;
  l.beam_spacing = t.number("beam_spacing_deg", 0.05, 30.0) * kDegree;
  l.sectors = static_cast<int>(t.integer("sectors", 1, 360));
  l.max_range = t.number("max_range_m", 0.5, 500.0);
  l.mount_height = t.number("mount_height_m", 0.01, 10.0);
  l.noise_variance = t.number_or("noise_variance_m2", 0.0, 0.0, 100.0);
  const double beams = l.fan / l.beam_spacing;
  if (std::fabs(beams - std::round(beams)) > 1e-6 ||
      static_cast<long>(std::round(beams)) % l.sectors != 0) {
    t.fail("beam_spacing_deg", "the fan must split into a whole number of beams per sector");
  }
  if (std::round(beams) > 4096) t.fail("beam_spacing_deg", "more than 4096 beams per ring");
  t.finish();
}

void read_reward(TomlFields t, RewardSpec& r) {
  r.goal_radius = t.number_or("goal_radius_m", r.goal_radius, 0.05, 100.0);
  r.goal_reward = t.number_or("goal_reward", r.goal_reward, -1e6, 1e6);
  r.collision_range = t.number_or("collision_range_m", r.collision_range, 0.0, 100.0);
  r.collision_reward = t.number_or("collision_reward", r.collision_reward, -1e6, 1e6);
  r.avoid_inner = t.number_or("avoid_inner_m", r.avoid_inner, 0.01, 100.0);
  r.avoid_outer = t.number_or("avoid_outer_m", r.avoid_outer, 0.01, 100.0);
  r.heading_window = t.number_or("heading_window_rad", r.heading_window, 0.0, kPi);
  r.heading_reward = t.number_or("heading_reward", r.heading_reward, -1e6, 1e6);
  r.distance_coefficient = t.number_or("distance_coefficient", r.distance_coefficient, -1e6, 1e6);
  r.time_reward = t.number_or("time_reward", r.time_reward, -1e6, 1e6);
  r.colregs_violation_reward =
      t.number_or("colregs_violation_reward", r.colregs_violation_reward, -1e6, 1e6);
  r.colregs_closeness_reward =
      t.number_or("colregs_closeness_reward", r.colregs_closeness_reward, -1e6, 1e6);
  r.colregs_closeness_length =
      t.number_or("colregs_closeness_length_m", r.colregs_closeness_length, 0.01, 1000.0);
  if (r.avoid_inner >= r.avoid_outer) t.fail("avoid_inner_m", "must be below avoid_outer_m");
  t.finish();
}

// The COLREG term scores encounters: without traffic it would silently stay 0.
void refuse_colregs_reward(TomlFields& top) {
  if (!top.has_table("reward")) return;
  TomlFields reward = top.table("reward");
  for (const char* key : {"colregs_violation_reward", "colregs_closeness_reward"}) {
    if (reward.number_or(key, 0.0, -1e6, 1e6) != 0) reward.fail(key, "needs a [traffic] section");
  }
}

void read_episode(TomlFields t, EpisodeSpec& e) {
  e.max_steps = static_cast<int>(t.integer_or("max_steps", e.max_steps, 1, 1000000));
  const std::string collision = t.string_or("collision", "hull_or_lidar");
  if (collision == "hull") {
    e.collision = CollisionRule::kHull;
  } else if (collision == "hull_or_lidar") {
    e.collision = CollisionRule::kHullOrLidar;
  } else {
    t.fail("collision", "'" + collision + "' unknown (hull, hull_or_lidar)");
  }
  const std::string start = t.string("start");
  if (start == "fixed") {
    e.start = StartRule::kFixed;
    e.start_x = t.number("start_x_m", -kFar, kFar);
    e.start_y = t.number("start_y_m", -kFar, kFar);
    e.start_heading = t.number_or("start_heading_deg", 45.0, -360.0, 360.0) * kDegree;
  } else if (start == "random") {
    e.start = StartRule::kRandom;
  } else {
    t.fail("start", "'" + start + "' unknown (fixed, random)");
  }
  e.clearance = t.number_or("clearance_m", e.clearance, 0.0, 100.0);
  e.margin = t.number_or("margin_m", e.margin, 0.0, 100.0);
  e.min_goal_distance = t.number_or("min_goal_distance_m", e.min_goal_distance, 0.0, 1e4);
  e.max_goal_distance = t.number_or("max_goal_distance_m", e.max_goal_distance, 0.1, 1e4);
  e.obstacle_jitter = t.number_or("obstacle_jitter_m", 0.0, 0.0, 100.0);
  e.face_goal = t.boolean_or("face_goal", false);
  e.start_underway = t.boolean_or("start_underway", false);
  if (e.min_goal_distance >= e.max_goal_distance) {
    t.fail("min_goal_distance_m", "must be below max_goal_distance_m");
  }
  t.finish();
}

void read_targets(TomlFields t, TargetChannelSpec& c) {
  c.count = static_cast<int>(t.integer("count", 1, kMaxTrafficVessels));
  c.range = t.number_or("range_m", c.range, 1.0, 1e4);
  c.position_sigma = t.number_or("position_sigma_m", c.position_sigma, 0.0, 100.0);
  c.velocity_sigma = t.number_or("velocity_sigma_mps", c.velocity_sigma, 0.0, 10.0);
  c.dropout = t.number_or("dropout", c.dropout, 0.0, 1.0);
  c.tcpa_horizon = t.number_or("tcpa_horizon_s", c.tcpa_horizon, 1.0, 1e4);
  t.finish();
}

// Horizontal distance from a point to an obstacle's footprint (negative inside).
double footprint_distance(const ObstacleSpec& o, double x, double y) {
  const double dx = x - o.x, dy = y - o.y;
  if (!is_box(o.kind)) return std::hypot(dx, dy) - o.radius;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  const double lx = std::fabs(c * dx + s * dy) - 0.5 * o.length;
  const double ly = std::fabs(-s * dx + c * dy) - 0.5 * o.width;
  const double outside = std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
  return outside > 0 ? outside : std::max(lx, ly);
}

// Merges `over` into `base`: tables key by key, anything else replaced whole. Nodes are moved,
// since a copied toml++ node forgets its source region, which errors name.
void merge_table(toml::table& base, toml::table&& over) {
  for (auto&& [key, node] : over) {
    toml::table* into = base[key].as_table();
    if (into != nullptr && node.is_table()) {
      merge_table(*into, std::move(*node.as_table()));
    } else {
      base.insert_or_assign(key, std::move(node));
    }
  }
}

// A file a scenario names: relative to the scenario's folder unless absolute.
std::string beside(const std::string& base_dir, const std::string& file) {
  return std::filesystem::path(file).is_absolute()
             ? file
             : (std::filesystem::path(base_dir) / file).string();
}

void read_scenario_table(TomlFields t, const std::string& base_dir, ScenarioSpec& s) {
  s.name = t.string("name");
  const std::string vessel_path = beside(base_dir, t.string("vessel"));
  try {
    s.vessel = load_vessel_file(vessel_path);
  } catch (const InputError& error) {
    t.fail("vessel", std::string("cannot load the vessel file: ") + error.what());
  }
  t.finish();
}

// [chart]: the area, water and layout are the chart's (usv/chart_scenario.hpp)
ChartSpec read_chart(TomlFields& top, const std::string& base_dir) {
  TomlFields t = top.table("chart");
  const std::string path = beside(base_dir, t.string("file"));
  ChartSpec chart;
  try {
    chart = load_chart_file(path);
  } catch (const InputError& error) {
    t.fail("file", std::string("cannot load the chart: ") + error.what());
  }
  t.finish();
  for (const char* table : {"water", "arena", "generator"}) {
    if (top.has_table(table)) {
      top.fail(table, "a [chart] scenario takes its water, area and layout from the chart");
    }
  }
  return chart;
}

void read_step(TomlFields t, StepSpec& step) {
  step.physics_dt = t.number_or("physics_dt_s", step.physics_dt, 1e-4, 0.1);
  step.substeps = static_cast<int>(t.integer_or("substeps", step.substeps, 1, 1000));
  t.finish();
}

void read_arena(TomlFields t, ScenarioSpec& s) {
  s.arena_width = t.number("width_m", 1.0, kFar);
  s.arena_height = t.number("height_m", 1.0, kFar);
  t.finish();
}

void read_obstacles(TomlFields& top, bool chart, ScenarioSpec& s) {
  for (auto& t : top.table_array("buoy"))
    s.obstacles.push_back(read_obstacle(t, ObstacleKind::kBuoy));
  for (auto& t : top.table_array("drum"))
    s.obstacles.push_back(read_obstacle(t, ObstacleKind::kDrum));
  for (auto& t : top.table_array("reef"))
    s.obstacles.push_back(read_obstacle(t, ObstacleKind::kReef));
  if (s.obstacles.size() > 64) top.fail("buoy", "at most 64 obstacles");
  if (chart && !s.obstacles.empty()) {
    top.fail("buoy",
             "a [chart] scenario's obstacles are the chart's: no [[buoy]], [[drum]] or "
             "[[reef]] of its own");
  }
}

void read_drums(TomlFields t, DrumSpec& d) {
  d.windage = t.number_or("windage", d.windage, 0.0, 1.0);
  d.time_constant = t.number_or("time_constant_s", d.time_constant, 0.01, 100.0);
  t.finish();
}

void read_memory(TomlFields t, MemorySpec& m) {
  m.sectors = static_cast<int>(t.integer("sectors", 4, kMaxMemorySectors));
  m.range = t.number_or("range_m", m.range, 1.0, 100.0);
  m.age = t.number_or("age_s", m.age, 0.0, 3600.0);
  m.cell = t.number_or("cell_m", m.cell, 0.05, 5.0);
  // the grid around the boat holds 2 range / cell cells a side (docs/environment.md)
  if (m.range / m.cell > kMaxMemoryReach) {
    t.fail("cell_m", "range_m / cell_m must not exceed " + std::to_string(kMaxMemoryReach));
  }
  t.finish();
}

void read_observation(TomlFields t, ObservationSpec& o) {
  o.normalize = t.boolean_or("normalize", true);
  o.goal_distance_scale = t.number_or("goal_distance_scale_m", 0.0, 1.0, 1e6);
  if (t.has_table("targets")) read_targets(t.table("targets"), o.targets);
  if (t.has_table("memory")) read_memory(t.table("memory"), o.memory);
  t.finish();
}

// One line of TOML, or `@FILE`: a TOML file of tables merged whole, named by its path in errors
// (a shipped overlay by its short name: `@realism/rtk` is scenarios/realism/rtk.toml).
toml::table parse_override(const std::string& line) {
  if (!line.starts_with("@")) return parse_toml(line, "--set '" + line + "'");
  const std::string path = resolve_scenario_path(line.substr(1));
  return parse_toml(read_text_file(path), path);
}

// Combinations that no single key can check.
void check_combinations(const ScenarioSpec& s, const std::string& source_name) {
  const EpisodeSpec& e = s.episode;
  if (e.margin * 2 >= std::min(s.arena_width, s.arena_height)) {
    throw InputError(source_name + ": episode.margin_m: leaves no room inside the arena");
  }
  if (e.start != StartRule::kFixed) return;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const double gap = footprint_distance(s.obstacles[i], e.start_x, e.start_y);
    if (gap < e.clearance + 0.5 * s.vessel.hull.length) {
      throw InputError(source_name + ": episode.start_x_m: the fixed start (" +
                       std::to_string(e.start_x) + ", " + std::to_string(e.start_y) +
                       ") overlaps obstacle " + std::to_string(i) + " (gap " + std::to_string(gap) +
                       " m < clearance + half hull length)");
    }
  }
}

}  // namespace

ScenarioSpec parse_scenario(const std::string& text, const std::string& source_name,
                            const std::string& base_dir,
                            const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, source_name);
  for (const std::string& line : overrides) merge_table(root, parse_override(line));
  TomlFields top(root, source_name, "");
  ScenarioSpec s;
  s.source = source_name;
  read_scenario_table(top.table("scenario"), base_dir, s);
  std::optional<ChartSpec> chart;
  if (top.has_table("chart")) {
    chart = read_chart(top, base_dir);
  } else {
    detail::read_water(top.table("water"), s.water);
  }
  if (top.has_table("step")) read_step(top.table("step"), s.step);
  if (!chart) read_arena(top.table("arena"), s);
  read_obstacles(top, chart.has_value(), s);
  read_lidar(top.table("lidar"), s.lidar);
  if (top.has_table("reward")) read_reward(top.table("reward"), s.reward);
  read_episode(top.table("episode"), s.episode);
  if (top.has_table("drums")) read_drums(top.table("drums"), s.drums);
  if (top.has_table("observation")) read_observation(top.table("observation"), s.observation);
  if (top.has_table("timing")) detail::read_timing(top.table("timing"), s);
  if (top.has_table("sensors")) detail::read_sensors(top.table("sensors"), s.sensors);
  if (top.has_table("vessel_variation")) {
    detail::read_vessel_variation(top.table("vessel_variation"), s.vessel_variation);
  }
  if (top.has_table("generator")) {
    s.generator = detail::read_generator(top.table("generator"), s);
    // worlds of one env may differ in arena: the observation must read a distance alike in all
    if (s.observation.normalize && s.observation.goal_distance_scale <= 0) {
      top.fail("generator",
               "needs observation.goal_distance_scale_m (a fixed goal-distance "
               "scale, since each world draws its own arena)");
    }
  }
  if (top.has_table("traffic")) {
    if (chart) top.fail("traffic", "traffic on a [chart] scenario is not supported yet");
    s.traffic = detail::read_traffic(top.table("traffic"), s, base_dir);
  }
  if (!s.traffic) refuse_colregs_reward(top);
  if (chart) {
    // a policy's goal distances must read alike on any chart: the scale is the file's to say
    if (s.observation.normalize && s.observation.goal_distance_scale <= 0) {
      top.fail("chart",
               "needs observation.goal_distance_scale_m (the goal-distance scale the policy was "
               "trained with, e.g. the training arena's diagonal)");
    }
    s = chart_scenario(s, *chart);
    s.source = source_name;
  }
  top.finish();
  check_combinations(s, source_name);
  return s;
}

ScenarioSpec load_scenario_file(const std::string& path,
                                const std::vector<std::string>& overrides) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_scenario(read_text_file(path), path, base.empty() ? "." : base, overrides);
}

}  // namespace usv

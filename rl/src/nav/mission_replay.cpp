// Mission replays: the file and the player (usvrl/nav/mission_replay.hpp).
#include "usvrl/nav/mission_replay.hpp"

#include "io/json_io.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"
#include "usv/real.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

namespace usv::rl::nav {
namespace {

constexpr const char* kFormat = "usv-mission-replay-1";

Outcome parse_outcome(const std::string& s, const std::string& where) {
  for (Outcome o : {Outcome::kNone, Outcome::kSuccess, Outcome::kCollision, Outcome::kLost,
                    Outcome::kDiverged}) {
    if (s == outcome_name(o)) return o;
  }
  throw InputError(where + ": outcome: unknown \"" + s + "\"");
}

// Where a replay's points lie: on its chart, whose sides are at most 100 km (kMaxSide of
// engine/src/chart/chart_file.cpp, a coupling), a mission's heading within the chart's +-360
// degrees; poses and actions were the engine's floats.
constexpr double kMaxCoordinate = 1e5;          // [m]
constexpr double kMaxHeading = 2 * kPi + 1e-9;  // [rad]
constexpr double kMaxFloat = std::numeric_limits<float>::max();

// The fields of a replay file, each refused unless it is what save_replay writes there: a number
// in range (the engine holds a mission in floats, so a start at 1e300 would put the hull at
// infinity) or an integer of the field's type (json_integer: nlohmann's get<int> converts doubles
// and bools, and 1e300 to an int is undefined behaviour), naming the file and the field.
class Fields {
 public:
  explicit Fields(const std::string& path) : path_(path) {}
  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw InputError(path_ + ": " + field + ": " + why);
  }
  const nlohmann::json& at(const nlohmann::json& object, const std::string& key) const {
    if (!object.is_object()) fail(key, "missing (the file is not a JSON object)");
    const auto it = object.find(key);
    if (it == object.end()) fail(key, "missing");
    return *it;
  }
  // an array of `size` entries (0: any number)
  const nlohmann::json& array(const nlohmann::json& v, const std::string& field,
                              std::size_t size) const {
    if (!v.is_array() || (size > 0 && v.size() != size)) {
      fail(field, size > 0 ? "expected an array of " + std::to_string(size) + " numbers, got " +
                                 json_shown(v)
                           : "expected an array, got " + json_shown(v));
    }
    return v;
  }
  double number(const nlohmann::json& v, const std::string& field, double limit) const {
    if (!v.is_number()) fail(field, "expected a number, got " + json_shown(v));
    const double x = v.get<double>();
    if (!(std::fabs(x) <= limit)) {
      fail(field, json_shown(v) + " is outside +-" + nlohmann::json(limit).dump());
    }
    return x;
  }
  template <class T>
  T integer(const nlohmann::json& v, const std::string& field) const {
    return json_integer<T>(v, path_, field);
  }
  bool flag(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > 1) {
      fail(field, "expected 0 or 1, got " + json_shown(v));
    }
    return v.get<std::uint64_t>() == 1;
  }
  std::string text(const nlohmann::json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "expected a string, got " + json_shown(v));
    return v.get<std::string>();
  }

 private:
  const std::string& path_;
};

}  // namespace

void save_replay(const MissionReplay& r, const std::string& path) {
  using nlohmann::ordered_json;
  ordered_json planned = ordered_json::array();
  for (const polygon::Point& p : r.planned) planned.push_back({p.x, p.y});
  // one row per action: push, turn, target x, target y, terminal, policy, x, y, psi
  ordered_json steps = ordered_json::array();
  for (const ReplayStep& s : r.steps) {
    steps.push_back({s.push, s.turn, s.target_x, s.target_y, s.terminal ? 1 : 0, s.policy ? 1 : 0,
                     s.x, s.y, s.psi});
  }
  const ChartMission& m = r.mission;
  const ordered_json out = {
      {"format", kFormat},
      {"map", r.map},
      {"scenario", r.scenario},
      {"seed", r.seed},
      {"world_key", r.world_key},
      {"max_steps", r.max_steps},
      {"mission", {m.start_x, m.start_y, m.start_heading, m.goal_x, m.goal_y}},
      {"controller", r.controller},
      {"outcome", outcome_name(r.outcome)},
      {"planned", planned},
      {"steps", steps}};
  write_file_atomic(path, out.dump() + "\n");
}

MissionReplay load_replay(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the replay file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  const Fields f(path);
  MissionReplay r;
  if (f.text(f.at(j, "format"), "format") != kFormat) {
    f.fail("format", std::string("not a mission replay (") + kFormat + ")");
  }
  r.map = f.text(f.at(j, "map"), "map");
  r.scenario = f.text(f.at(j, "scenario"), "scenario");
  r.seed = f.integer<std::uint64_t>(f.at(j, "seed"), "seed");
  r.world_key = f.integer<std::uint32_t>(f.at(j, "world_key"), "world_key");
  r.max_steps = f.integer<std::int32_t>(f.at(j, "max_steps"), "max_steps");
  if (r.max_steps < 1) f.fail("max_steps", "must be at least 1");
  // the mission: start x, y [m], heading [rad], goal x, y [m]
  const nlohmann::json& m = f.array(f.at(j, "mission"), "mission", 5);
  double mission[5];
  for (int k = 0; k < 5; ++k) {
    mission[k] =
        f.number(m[k], "mission[" + std::to_string(k) + "]", k == 2 ? kMaxHeading : kMaxCoordinate);
  }
  r.mission = ChartMission{mission[0], mission[1], mission[2], mission[3], mission[4]};
  r.controller = f.text(f.at(j, "controller"), "controller");
  r.outcome = parse_outcome(f.text(f.at(j, "outcome"), "outcome"), path);
  const nlohmann::json& planned = f.array(f.at(j, "planned"), "planned", 0);
  for (std::size_t k = 0; k < planned.size(); ++k) {
    const std::string field = "planned[" + std::to_string(k) + "]";
    const nlohmann::json& p = f.array(planned[k], field, 2);
    r.planned.push_back(
        {f.number(p[0], field, kMaxCoordinate), f.number(p[1], field, kMaxCoordinate)});
  }
  // one row per action: push, turn, target x, target y, terminal, policy, x, y, psi
  const nlohmann::json& steps = f.array(f.at(j, "steps"), "steps", 0);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string field = "steps[" + std::to_string(k) + "]";
    const nlohmann::json& s = f.array(steps[k], field, 9);
    ReplayStep step;
    step.push = static_cast<float>(f.number(s[0], field + ".push", kMaxFloat));
    step.turn = static_cast<float>(f.number(s[1], field + ".turn", kMaxFloat));
    step.target_x = f.number(s[2], field + ".target_x", kMaxCoordinate);
    step.target_y = f.number(s[3], field + ".target_y", kMaxCoordinate);
    step.terminal = f.flag(s[4], field + ".terminal");
    step.policy = f.flag(s[5], field + ".policy");
    step.x = f.number(s[6], field + ".x", kMaxFloat);
    step.y = f.number(s[7], field + ".y", kMaxFloat);
    step.psi = f.number(s[8], field + ".psi", kMaxFloat);
    r.steps.push_back(step);
  }
  if (r.steps.empty()) f.fail("steps", "the replay has none");
  return r;
}

ReplayPlayer::ReplayPlayer(const ScenarioSpec& scene, const MissionReplay& replay)
    : replay_(replay) {
  EnvConfig config;
  config.seed = replay.seed;
  config.world_key = {replay.world_key};
  const ChartMission& m = replay.mission;
  config.world_mission = {WorldMission{m.start_x, m.start_y, m.start_heading, m.goal_x, m.goal_y}};
  env_ = std::make_unique<BatchEnv>(scene, config);
  env_->reset();
}

ReplayPlayer::~ReplayPlayer() = default;

bool ReplayPlayer::step() {
  if (next_ >= static_cast<int>(replay_.steps.size()) || outcome_ != Outcome::kNone) return false;
  const ReplayStep& s = replay_.steps[next_];
  const State& state = env_->state();
  const double before_x = state.hull_x[0], before_y = state.hull_y[0];
  env_->set_goal(0, s.target_x, s.target_y, s.terminal);
  const float action[2] = {s.push, s.turn};
  env_->step(action);
  ++next_;
  const bool done = env_->terminated()[0] || env_->truncated()[0];
  // an episode that ended was reset in the same step: the recorder kept the pose before it
  const double x = done ? before_x : state.hull_x[0];
  const double y = done ? before_y : state.hull_y[0];
  max_error_ = std::max(max_error_, std::hypot(x - s.x, y - s.y));
  if (done) outcome_ = env_->episode_records()[0].outcome;
  return true;
}

}  // namespace usv::rl::nav

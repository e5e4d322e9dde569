// Mission replays: the file and the player (usvrl/nav/mission_replay.hpp).
#include "usvrl/nav/mission_replay.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace usv::rl::nav {
namespace {

constexpr const char* kFormat = "usv-mission-replay-1";

const char* outcome_text(Outcome o) {
  switch (o) {
    case Outcome::kSuccess:
      return "success";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kLost:
      return "lost";
    case Outcome::kDiverged:
      return "diverged";
    default:
      return "none";
  }
}

Outcome parse_outcome(const std::string& s, const std::string& where) {
  for (Outcome o : {Outcome::kNone, Outcome::kSuccess, Outcome::kCollision, Outcome::kLost,
                    Outcome::kDiverged}) {
    if (s == outcome_text(o)) return o;
  }
  throw InputError(where + ": outcome: unknown \"" + s + "\"");
}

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
      {"outcome", outcome_text(r.outcome)},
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
  std::string field;
  try {
    MissionReplay r;
    field = "format";
    if (j.at("format").get<std::string>() != kFormat) {
      throw InputError(path + ": format: not a mission replay (" + kFormat + ")");
    }
    field = "map";
    r.map = j.at("map").get<std::string>();
    field = "scenario";
    r.scenario = j.at("scenario").get<std::string>();
    field = "seed";
    r.seed = j.at("seed").get<std::uint64_t>();
    field = "world_key";
    r.world_key = j.at("world_key").get<std::uint32_t>();
    field = "max_steps";
    r.max_steps = j.at("max_steps").get<std::int32_t>();
    if (r.max_steps < 1) throw InputError(path + ": max_steps: must be at least 1");
    field = "mission";
    const std::vector<double> m = j.at("mission").get<std::vector<double>>();
    if (m.size() != 5) throw InputError(path + ": mission: needs 5 numbers");
    r.mission = ChartMission{m[0], m[1], m[2], m[3], m[4]};
    field = "controller";
    r.controller = j.at("controller").get<std::string>();
    field = "outcome";
    r.outcome = parse_outcome(j.at("outcome").get<std::string>(), path);
    field = "planned";
    for (const auto& p : j.at("planned")) {
      r.planned.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    }
    field = "steps";
    for (const auto& s : j.at("steps")) {
      if (s.size() != 9) throw InputError(path + ": steps: each row needs 9 numbers");
      ReplayStep step;
      step.push = s[0].get<float>();
      step.turn = s[1].get<float>();
      step.target_x = s[2].get<double>();
      step.target_y = s[3].get<double>();
      step.terminal = s[4].get<int>() != 0;
      step.policy = s[5].get<int>() != 0;
      step.x = s[6].get<double>();
      step.y = s[7].get<double>();
      step.psi = s[8].get<double>();
      if (!std::isfinite(step.push) || !std::isfinite(step.turn)) {
        throw InputError(path + ": steps: a non-finite action");
      }
      r.steps.push_back(step);
    }
    if (r.steps.empty()) throw InputError(path + ": steps: the replay has none");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": " + field + ": " + e.what());
  }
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

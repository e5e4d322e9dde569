// Demonstration files (docs/demos.md): JSON and the binary "USVDEMO1" form.
#include "usvrl/demos/demos.hpp"

#include "io/binary_io.hpp"
#include "io/json_io.hpp"

#include "usv/env_spec.hpp"
#include "usv/error.hpp"
#include "usv/files.hpp"
#include "usv/memory.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace usv::rl {
namespace {

constexpr char kDemoMagic[8] = {'U', 'S', 'V', 'D', 'E', 'M', 'O', '1'};
constexpr std::uint32_t kDemoVersion = 1;
// obs_dim's bound, a policy's on its input (policy_codec.hpp kMaxSize)
constexpr int kMaxObsDim = 100000;
// [B] per number of a set while to_json writes it, beyond the set itself: the tree holds a
// 16-byte nlohmann::json per number and about 400 B of map nodes per step of 97 numbers (20 B
// per number), twice (`root["episodes"] = episodes` copies it), beside the dumped text of
// ~14 characters per number that string growth may double (28 B): 68 B
constexpr std::uint64_t kJsonBytesPerNumber = 68;

std::string outcome_name(DemoOutcome o) {
  return o == DemoOutcome::kSuccess     ? "success"
         : o == DemoOutcome::kCollision ? "collision"
                                        : "lost";
}

using binary::fnv1a;
using binary::put;
using binary::put_array;
using binary::Reader;

std::string to_binary(const DemoSet& d) {
  std::string out(kDemoMagic, sizeof kDemoMagic);
  put(out, kDemoVersion);
  put(out, static_cast<std::uint32_t>(d.obs_dim));
  put(out, static_cast<std::uint32_t>(d.action_dim));
  put(out, static_cast<std::uint32_t>(d.scenario.size()));
  out += d.scenario;
  put(out, static_cast<std::uint64_t>(d.episodes.size()));
  for (const DemoEpisode& e : d.episodes) {
    put(out, e.seed);
    put(out, e.world);
    put(out, e.episode);
    put(out, static_cast<std::uint8_t>(e.outcome));
    put(out, static_cast<std::uint32_t>(e.steps()));
    put_array(out, e.observations);
    put_array(out, e.actions);
    put_array(out, e.rewards);
    put_array(out, e.dones);
  }
  put(out, fnv1a(out, out.size()));
  return out;
}

DemoSet from_binary(const std::string& bytes, const std::string& source) {
  if (bytes.size() < sizeof kDemoMagic + 8)
    throw InputError(source + ": file truncated (no header)");
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != fnv1a(bytes, body)) {
    throw InputError(source + ": checksum mismatch (the file is truncated or corrupted)");
  }
  Reader r(bytes, body, source);
  r.get<std::uint64_t>("magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version != kDemoVersion) {
    throw InputError(source + ": version: " + std::to_string(version) + " unsupported (expected " +
                     std::to_string(kDemoVersion) + ")");
  }
  DemoSet d;
  d.obs_dim = static_cast<int>(r.get<std::uint32_t>("obs_dim"));
  d.action_dim = static_cast<int>(r.get<std::uint32_t>("action_dim"));
  std::vector<char> name;
  r.get_array(name, r.get<std::uint32_t>("scenario length"), "scenario");
  d.scenario.assign(name.begin(), name.end());
  const auto count = r.get<std::uint64_t>("episodes");
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::string field = "episodes[" + std::to_string(i) + "]";
    DemoEpisode e;
    e.seed = r.get<std::uint64_t>(field + ".seed");
    e.world = r.get<std::uint32_t>(field + ".world");
    e.episode = r.get<std::uint32_t>(field + ".episode");
    e.outcome = static_cast<DemoOutcome>(r.get<std::uint8_t>(field + ".outcome"));
    const std::size_t steps = r.get<std::uint32_t>(field + ".steps");
    r.get_array(e.observations, steps * d.obs_dim, field + ".observations");
    r.get_array(e.actions, steps * d.action_dim, field + ".actions");
    r.get_array(e.rewards, steps, field + ".rewards");
    r.get_array(e.dones, steps, field + ".dones");
    d.episodes.push_back(std::move(e));
  }
  if (r.offset() != body) throw InputError(source + ": trailing bytes after the last episode");
  return d;
}

std::string to_json(const DemoSet& d) {
  nlohmann::json root = {{"format", "usv-demos"},
                         {"version", kDemoVersion},
                         {"scenario", d.scenario},
                         {"obs_dim", d.obs_dim},
                         {"action_dim", d.action_dim}};
  nlohmann::json episodes = nlohmann::json::array();
  for (const DemoEpisode& e : d.episodes) {
    nlohmann::json steps = nlohmann::json::array();
    for (int t = 0; t < e.steps(); ++t) {
      steps.push_back({{"obs", std::vector<float>(e.observations.begin() + t * d.obs_dim,
                                                  e.observations.begin() + (t + 1) * d.obs_dim)},
                       {"action", std::vector<float>(e.actions.begin() + t * d.action_dim,
                                                     e.actions.begin() + (t + 1) * d.action_dim)},
                       {"reward", e.rewards[t]},
                       {"done", e.dones[t] != 0}});
    }
    episodes.push_back({{"seed", e.seed},
                        {"world", e.world},
                        {"episode", e.episode},
                        {"outcome", outcome_name(e.outcome)},
                        {"steps", steps}});
  }
  root["episodes"] = episodes;
  return root.dump();
}

DemoSet from_json(const std::string& text, const std::string& source) {
  const nlohmann::json root = parse_json_file_text(text, source);
  const auto field = [&](const nlohmann::json& object, const std::string& key,
                         const std::string& path) -> const nlohmann::json& {
    if (!object.is_object() || !object.contains(key)) {
      throw InputError(source + ": " + path + key + ": missing");
    }
    return object.at(key);
  };
  try {
    if (field(root, "format", "").get<std::string>() != "usv-demos") {
      throw InputError(source + ": format: expected \"usv-demos\"");
    }
    const auto version = json_integer<std::uint32_t>(field(root, "version", ""), source, "version");
    if (version != kDemoVersion) {
      throw InputError(source + ": version: " + std::to_string(version) +
                       " unsupported (expected " + std::to_string(kDemoVersion) + ")");
    }
    DemoSet d;
    d.scenario = field(root, "scenario", "").get<std::string>();
    d.obs_dim = json_integer<int>(field(root, "obs_dim", ""), source, "obs_dim", 1, kMaxObsDim);
    d.action_dim = json_integer<int>(field(root, "action_dim", ""), source, "action_dim");
    const nlohmann::json& episodes = field(root, "episodes", "");
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      const std::string path = "episodes[" + std::to_string(i) + "].";
      const nlohmann::json& je = episodes[i];
      DemoEpisode e;
      e.seed = json_integer<std::uint64_t>(field(je, "seed", path), source, path + "seed");
      e.world = json_integer<std::uint32_t>(field(je, "world", path), source, path + "world");
      e.episode = json_integer<std::uint32_t>(field(je, "episode", path), source, path + "episode");
      const std::string outcome = field(je, "outcome", path).get<std::string>();
      e.outcome = outcome == "success"     ? DemoOutcome::kSuccess
                  : outcome == "collision" ? DemoOutcome::kCollision
                                           : DemoOutcome::kLost;
      if (outcome != "success" && outcome != "collision" && outcome != "lost") {
        throw InputError(source + ": " + path + "outcome: '" + outcome + "' unknown");
      }
      const nlohmann::json& steps = field(je, "steps", path);
      for (std::size_t t = 0; t < steps.size(); ++t) {
        const std::string step = path + "steps[" + std::to_string(t) + "].";
        const auto obs = field(steps[t], "obs", step).get<std::vector<float>>();
        const auto action = field(steps[t], "action", step).get<std::vector<float>>();
        if (static_cast<int>(obs.size()) != d.obs_dim) {
          throw InputError(source + ": " + step + "obs: " + std::to_string(obs.size()) +
                           " values, obs_dim is " + std::to_string(d.obs_dim));
        }
        if (static_cast<int>(action.size()) != d.action_dim) {
          throw InputError(source + ": " + step + "action: " + std::to_string(action.size()) +
                           " values, action_dim is " + std::to_string(d.action_dim));
        }
        e.observations.insert(e.observations.end(), obs.begin(), obs.end());
        e.actions.insert(e.actions.end(), action.begin(), action.end());
        e.rewards.push_back(field(steps[t], "reward", step).get<float>());
        e.dones.push_back(field(steps[t], "done", step).get<bool>() ? 1 : 0);
      }
      d.episodes.push_back(std::move(e));
    }
    return d;
  } catch (const nlohmann::json::exception& error) {
    throw InputError(source + ": wrong type: " + error.what());
  }
}

}  // namespace

long long DemoSet::transitions() const {
  long long n = 0;
  for (const DemoEpisode& e : episodes) n += e.steps();
  return n;
}

void validate_demos(const DemoSet& d, const std::string& source) {
  if (d.obs_dim < 1 || d.obs_dim > kMaxObsDim) throw InputError(source + ": obs_dim: out of range");
  if (d.action_dim != 2) throw InputError(source + ": action_dim: must be 2 (push, turn)");
  if (d.episodes.empty()) throw InputError(source + ": episodes: none");
  for (std::size_t i = 0; i < d.episodes.size(); ++i) {
    const DemoEpisode& e = d.episodes[i];
    const std::string where = source + ": episodes[" + std::to_string(i) + "].";
    const std::size_t steps = e.rewards.size();
    if (steps == 0) throw InputError(where + "steps: empty episode");
    if (e.observations.size() != steps * d.obs_dim || e.actions.size() != steps * 2 ||
        e.dones.size() != steps) {
      throw InputError(where +
                       "steps: observations, actions, rewards and dones disagree in length");
    }
    for (std::size_t t = 0; t + 1 < steps; ++t) {
      if (e.dones[t])
        throw InputError(where + "dones: done before the last step " + std::to_string(t));
    }
    if (!e.dones.back()) throw InputError(where + "dones: incomplete episode (last step not done)");
    for (const float v : e.observations) {
      if (!std::isfinite(v)) throw InputError(where + "observations: non-finite value");
    }
    for (const float v : e.rewards) {
      if (!std::isfinite(v)) throw InputError(where + "rewards: non-finite value");
    }
    for (const float v : e.actions) {
      if (!std::isfinite(v) || v < -1.0f || v > 1.0f) {
        throw InputError(where + "actions: value outside [-1, 1]");
      }
    }
    const auto o = static_cast<std::uint8_t>(e.outcome);
    if (o < 1 || o > 3) throw InputError(where + "outcome: unknown code " + std::to_string(o));
  }
}

namespace {

bool is_json_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

}  // namespace

void save_demos(const DemoSet& demos, const std::string& path) {
  validate_demos(demos, path);
  write_file_atomic(path, is_json_path(path) ? to_json(demos) : to_binary(demos));
}

std::uint64_t require_demo_memory(const ScenarioSpec& scenario, int episodes,
                                  const std::string& file, const std::string& what) {
  const auto obs_dim = static_cast<std::uint64_t>(describe(scenario).obs_dim);
  // a step of the set: its observation row, action, reward and done
  const std::uint64_t step = (obs_dim + kActionDim + 1) * sizeof(float) + 1;
  std::uint64_t per_step = step;
  if (!file.empty()) {
    // to_binary's string holds the same bytes again; to_json's tree, its copy in the root and
    // its text are alive at once (kJsonBytesPerNumber)
    per_step += is_json_path(file) ? (obs_dim + kActionDim + 1) * kJsonBytesPerNumber : step;
  }
  const auto steps = static_cast<std::uint64_t>(scenario.episode.max_steps);
  return require_memory(
      MemoryRequest{what + " " + std::to_string(episodes), static_cast<std::uint64_t>(episodes),
                    memory_product(steps, per_step, sizeof(DemoEpisode)), 0,
                    "expert episodes of up to " + std::to_string(steps) + " steps of " +
                        scenario.name + (file.empty() ? std::string() : " and their file image")});
}

DemoSet load_demos(const std::string& path, int expected_obs_dim) {
  const std::string bytes = binary::read_file_bytes(path);
  const bool binary = bytes.size() >= sizeof kDemoMagic &&
                      std::memcmp(bytes.data(), kDemoMagic, sizeof kDemoMagic) == 0;
  DemoSet d = binary ? from_binary(bytes, path) : from_json(bytes, path);
  validate_demos(d, path);
  if (expected_obs_dim > 0 && d.obs_dim != expected_obs_dim) {
    throw InputError(path + ": obs_dim: " + std::to_string(d.obs_dim) +
                     " does not match the scenario's observation size " +
                     std::to_string(expected_obs_dim));
  }
  return d;
}

}  // namespace usv::rl

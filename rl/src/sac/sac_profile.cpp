// SAC profile files (scenarios/sac/*.toml, docs/learner.md#sac): every key required, so a file
// is the whole configuration.
#include "usvrl/sac/sac.hpp"

#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

#include <filesystem>

namespace usv::rl {

SacSpec sac_default_profile() { return SacSpec{}; }

SacSpec load_sac_profile_file(const std::string& path) {
  const toml::table root = parse_toml(read_text_file(path), path);
  TomlFields top(root, path, "");
  SacSpec s;
  s.profile = std::filesystem::path(path).stem().string();
  {
    TomlFields t = top.table("sac");
    const auto flag = [&t](const char* key) {
      if (!t.has(key)) t.fail(key, "missing (required true or false)");
      return t.boolean_or(key, false);
    };
    s.gamma = t.number("gamma", 0.0, 1.0);
    s.tau = t.number("tau", 0.0, 1.0);
    s.batch_size = static_cast<int>(t.integer("batch_size", 1, 65536));
    s.buffer_size = t.integer("buffer_size", 1, 100000000);
    s.learning_starts = t.integer("learning_starts", 0, 1000000000);
    s.updates_per_step = static_cast<int>(t.integer("updates_per_step", 0, 10000));
    s.actor_learning_rate = t.number("actor_learning_rate", 0.0, 1.0);
    s.critic_learning_rate = t.number("critic_learning_rate", 0.0, 1.0);
    s.alpha_learning_rate = t.number("alpha_learning_rate", 0.0, 1.0);
    s.initial_alpha = t.number("initial_alpha", 1e-12, 1e6);
    s.autotune = flag("autotune");
    s.target_entropy = t.number("target_entropy", -100.0, 100.0);
    s.log_std_min = t.number("log_std_min", -20.0, 0.0);
    s.log_std_max = t.number("log_std_max", 0.0, 5.0);
    t.finish();
  }
  {
    TomlFields t = top.table("network");
    s.hidden.clear();
    for (const double h : t.number_list("hidden", 1, 100000)) {
      if (h != static_cast<int>(h)) t.fail("hidden", "sizes must be whole numbers");
      s.hidden.push_back(static_cast<int>(h));
    }
    if (s.hidden.empty()) t.fail("hidden", "needs at least one hidden layer");
    t.finish();
  }
  top.finish();
  return s;
}

std::string resolve_sac_profile_path(const std::string& name_or_path) {
  return resolve_shipped_path("sac", name_or_path);
}

}  // namespace usv::rl

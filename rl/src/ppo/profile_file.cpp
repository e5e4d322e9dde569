// PPO profile files (docs/learner.md).
#include "usvrl/ppo/profile_file.hpp"

#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

#include <filesystem>

namespace usv::rl {

namespace {

void read_ppo(TomlFields t, const std::string& path, PpoSpec& s) {
  s.profile = std::filesystem::path(path).stem().string();
  s.epochs = static_cast<int>(t.integer("epochs", 1, 10000));
  // a count of minibatches, or their size in samples: one of the two
  if (t.has("minibatches") == t.has("minibatch_size")) {
    t.fail("minibatches", "set exactly one of minibatches and minibatch_size");
  }
  if (t.has("minibatches")) {
    s.minibatches = static_cast<int>(t.integer("minibatches", 1, 100000));
  } else {
    s.minibatch_size = static_cast<int>(t.integer("minibatch_size", 1, 10000000));
  }
  s.gamma = t.number("gamma", 0.0, 1.0);
  s.gae_lambda = t.number("gae_lambda", 0.0, 1.0);
  s.clip = t.number("clip", 0.0, 10.0);
  s.actor_learning_rate = t.number("actor_learning_rate", 0.0, 1.0);
  s.critic_learning_rate = t.number("critic_learning_rate", 0.0, 1.0);
  s.value_coefficient = t.number("value_coefficient", 0.0, 1000.0);
  s.entropy_coefficient = t.number("entropy_coefficient", -1.0, 1.0);
  const auto flag = [&t](const char* key) {
    if (!t.has(key)) t.fail(key, "missing (required true or false)");
    return t.boolean_or(key, false);
  };
  s.normalize_returns = flag("normalize_returns");
  s.normalize_advantages = flag("normalize_advantages");
  s.normalize_observations = flag("normalize_observations");
  s.anneal_learning_rate = flag("anneal_learning_rate");
  s.max_grad_norm = t.number("max_grad_norm", 0.0, 1e6);
  s.target_kl = t.number("target_kl", 0.0, 100.0);
  s.bootstrap_truncation = flag("bootstrap_truncation");
  s.bootstrap_cut = flag("bootstrap_cut");
  // optional: 1, the single-process learner, unless set (docs/distributed.md)
  if (t.has("shards")) s.shards = static_cast<int>(t.integer("shards", 1, 4096));
  // optional: the paper's 512-256 unless set
  if (t.has("critic_hidden")) {
    s.critic_hidden.clear();
    for (const double width : t.number_list("critic_hidden", 1, 4096)) {
      if (width != static_cast<int>(width)) t.fail("critic_hidden", "widths are integers");
      s.critic_hidden.push_back(static_cast<int>(width));
    }
    if (s.critic_hidden.empty()) t.fail("critic_hidden", "at least one hidden layer");
  }
  t.finish();
}

void read_rollout(TomlFields t, LearnerProfile& p) {
  p.worlds = static_cast<int>(t.integer("worlds", 1, 1 << 20));
  p.rollout_steps = static_cast<int>(t.integer("steps", 1, 100000));
  t.finish();
}

void read_policy(TomlFields t, LearnerProfile& p) {
  p.initial_std = t.number("initial_std", 1e-6, 100.0);
  if (!t.has("learn_std")) t.fail("learn_std", "missing (required true or false)");
  p.learn_std = t.boolean_or("learn_std", true);
  t.finish();
}

DemoSchedule read_demos(TomlFields t) {
  DemoSchedule d;
  const std::string mode = t.string("mode");
  if (mode != "bc" && mode != "paper") t.fail("mode", "expected \"bc\" or \"paper\"");
  d.mode = mode == "bc" ? DemoMode::kBc : DemoMode::kPaper;
  d.fraction = t.number("fraction", 0.0, 0.9);
  d.bc_weight = t.number("bc_weight", 0.0, 1000.0);
  d.bc_decay = t.number("bc_decay", 0.0, 1.0);
  // optional: the expert's labels of the policy's own states (docs/learner.md#expert-labels)
  d.label_worlds = static_cast<int>(t.integer_or("label_worlds", 0, 0, 1 << 20));
  d.label_capacity =
      static_cast<int>(t.integer_or("label_capacity", d.label_worlds > 0 ? 131072 : 0, 0, 1 << 24));
  if (d.label_worlds > 0 && d.mode != DemoMode::kBc) {
    t.fail("label_worlds", "expert labels need mode = \"bc\"");
  }
  if (d.label_worlds > 0 && d.label_capacity < 1) {
    t.fail("label_capacity", "must be at least 1 when label_worlds is set");
  }
  t.finish();
  return d;
}

}  // namespace

LearnerProfile load_profile_file(const std::string& path) {
  const toml::table root = parse_toml(read_text_file(path), path);
  TomlFields top(root, path, "");
  LearnerProfile p;
  read_ppo(top.table("ppo"), path, p.ppo);
  read_rollout(top.table("rollout"), p);
  read_policy(top.table("policy"), p);
  if (top.has_table("demos")) p.demos = read_demos(top.table("demos"));
  top.finish();
  return p;
}

TrainSpec train_spec_of(const LearnerProfile& profile) {
  TrainSpec spec;
  spec.ppo = profile.ppo;
  spec.initial_std = profile.initial_std;
  spec.learn_std = profile.learn_std;
  spec.worlds = profile.worlds;
  spec.rollout_steps = profile.rollout_steps;
  if (profile.demos) {
    spec.demo_mode = profile.demos->mode;
    spec.demo_fraction = profile.demos->fraction;
    spec.bc_weight = profile.demos->bc_weight;
    spec.bc_decay = profile.demos->bc_decay;
    spec.label_worlds = profile.demos->label_worlds;
    spec.label_capacity = profile.demos->label_capacity;
  }
  return spec;
}

std::string resolve_profile_path(const std::string& name_or_path) {
  return resolve_shipped_path("ppo", name_or_path);
}

}  // namespace usv::rl

// Fuzz harness: policy files (docs/policy-format.md), binary and JSON, through load_policy, as
// given and resealed (fuzz_input.hpp); an accepted policy must then act on a zero observation
// (its shapes are consistent) with finite actions.
#include "fuzz_input.hpp"
#include "fuzz_policy.hpp"
#include "usvrl/policy/policy_file.hpp"

#include <cmath>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeds_written = [] {
    const std::string dir = usv::fuzz::seed_folder();
    if (dir.empty()) return false;
    // a small policy of the format's every part (a hidden layer, the normaliser), in each form
    usv::rl::Policy p = usv::fuzz::small_policy(6);
    usv::rl::save_policy(p, dir + "/small.usvpol");
    usv::rl::save_policy(p, dir + "/small.json");
    // version 3: an observation contract with a target channel (one ring of 2 sectors, 1 target)
    usv::rl::Policy t = p;
    t.spec.sizes = {13, 3, 2};
    t.layers[0].weight.setConstant(3, 13, 0.25f);
    t.normalizer.mean.setConstant(13, 0.5f);
    t.normalizer.inv_std.setConstant(13, 2.0f);
    usv::rl::ObservationContract& c = t.contract;
    c.present = true;
    c.ring_elevations = {0.0174};
    c.sectors = 2;
    c.beams = 4;
    c.fan = 3.14159;
    c.beam_spacing = 0.785;
    c.max_range = 10;
    c.mount_height = 0.35;
    c.action_period = 0.1;
    c.ring_reach = {10.0f};
    c.target_count = 1;
    c.target_range = 50;
    c.target_tcpa_horizon = 60;
    c.target_scale = usv::TargetScale{0.02f, 0.5f, 1.0f / 60};
    usv::rl::save_policy(t, dir + "/targets.usvpol");
    usv::rl::save_policy(t, dir + "/targets.json");
    return true;
  }();
  static_cast<void>(seeds_written);
  const std::string text = usv::fuzz::bytes(data, size);
  for (const std::string& variant : {text, usv::fuzz::resealed(text)}) {
    const std::string path = usv::fuzz::write_scratch(variant, ".usvpol");
    usv::rl::Policy policy;
    if (!usv::fuzz::accepts([&] { policy = usv::rl::load_policy(path); })) continue;
    const std::vector<float> observation(static_cast<std::size_t>(policy.obs_dim()), 0.0f);
    std::vector<float> action(static_cast<std::size_t>(policy.action_dim()), 0.0f);
    policy.act(observation.data(), 1, action.data());
    for (const float a : action) {
      if (!std::isfinite(a)) std::abort();
    }
  }
  return 0;
}

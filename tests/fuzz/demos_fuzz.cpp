// Fuzz harness: demonstration sets (docs/demos.md), JSON and binary, through load_demos; binary
// inputs are tried as given and resealed (fuzz_input.hpp).
#include "fuzz_input.hpp"
#include "usvrl/demos/demos.hpp"

#include "usv/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeds_written = [] {
    const std::string dir = usv::fuzz::seed_folder();
    if (dir.empty()) return false;
    // the last 3 steps of an expert episode (still complete: done on its last step), so the
    // seed stays small, in each form
    const usv::ScenarioSpec scenario = usv::load_scenario_file(USV_SCENARIO_DIR "/phase1.toml");
    usv::rl::DemoSet demos = usv::rl::generate_expert_demos(scenario, 1, 3);
    usv::rl::DemoEpisode& e = demos.episodes.front();
    const std::size_t drop = static_cast<std::size_t>(e.steps() - 3);
    const std::size_t obs = static_cast<std::size_t>(demos.obs_dim);
    e.observations.erase(e.observations.begin(), e.observations.begin() + drop * obs);
    e.actions.erase(e.actions.begin(), e.actions.begin() + drop * 2);
    e.rewards.erase(e.rewards.begin(), e.rewards.begin() + drop);
    e.dones.erase(e.dones.begin(), e.dones.begin() + drop);
    usv::rl::save_demos(demos, dir + "/phase1.usvdemo");
    usv::rl::save_demos(demos, dir + "/phase1.json");
    return true;
  }();
  static_cast<void>(seeds_written);
  const std::string text = usv::fuzz::bytes(data, size);
  for (const std::string& variant : {text, usv::fuzz::resealed(text)}) {
    const std::string path = usv::fuzz::write_scratch(variant, ".usvdemo");
    usv::fuzz::accepts([&] { usv::rl::load_demos(path); });
  }
  return 0;
}

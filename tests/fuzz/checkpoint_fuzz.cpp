// Fuzz harness: trainer checkpoints (docs/learner.md) through Trainer::load_checkpoint, as given
// and resealed (fuzz_input.hpp). The seed is a checkpoint of this same trainer (config "fuzz"),
// so mutations start from a file the loader accepts.
#include "fuzz_input.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static usv::rl::Trainer trainer = [] {
    usv::rl::TrainSpec spec;
    spec.worlds = 1;
    spec.threads = 1;
    usv::rl::Trainer t(usv::load_scenario_file(USV_SCENARIO_DIR "/phase1.toml"), spec);
    if (const std::string dir = usv::fuzz::seed_folder(); !dir.empty()) {
      t.save_checkpoint(dir + "/phase1.usvckpt", "fuzz");
    }
    return t;
  }();
  const std::string text = usv::fuzz::bytes(data, size);
  for (const std::string& variant : {text, usv::fuzz::resealed(text)}) {
    const std::string path = usv::fuzz::write_scratch(variant, ".usvckpt");
    usv::fuzz::accepts([&] { trainer.load_checkpoint(path, "fuzz"); });
  }
  return 0;
}

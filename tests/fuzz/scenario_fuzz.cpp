// Fuzz harness: scenario files (docs/scenario-format.md) through parse_scenario, then the batch env
// an accepted scenario builds (what every tool does next).
#include "fuzz_input.hpp"

#include "usv/env.hpp"
#include "usv/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = usv::fuzz::bytes(data, size);
  usv::fuzz::accepts([&] {
    const usv::ScenarioSpec spec = usv::parse_scenario(text, "fuzz.toml", USV_SCENARIO_DIR);
    usv::BatchEnv env(spec, usv::EnvConfig{});
    env.reset();
  });
  return 0;
}

// Fuzz harness: PPO profile files (scenarios/ppo/*.toml) through load_profile_file.
#include "fuzz_input.hpp"
#include "usvrl/ppo/profile_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".toml");
  usv::fuzz::accepts([&] { usv::rl::load_profile_file(path); });
  return 0;
}

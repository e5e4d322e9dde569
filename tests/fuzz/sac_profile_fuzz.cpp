// Fuzz harness: SAC profile files (scenarios/sac/*.toml) through load_sac_profile_file.
#include "fuzz_input.hpp"
#include "usvrl/sac/sac.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".toml");
  usv::fuzz::accepts([&] { usv::rl::load_sac_profile_file(path); });
  return 0;
}

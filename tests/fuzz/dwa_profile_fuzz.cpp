// Fuzz harness: DWA settings files (scenarios/dwa/*.toml) through load_dwa_file.
#include "fuzz_input.hpp"
#include "usvrl/planners/dwa.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".toml");
  usv::fuzz::accepts([&] { usv::rl::load_dwa_file(path); });
  return 0;
}

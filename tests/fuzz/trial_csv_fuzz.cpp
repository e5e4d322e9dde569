// Fuzz harness: trial data CSV (docs/maneuvering.md#csv) through load_trial_csv.
#include "fuzz_input.hpp"

#include "usv/trials.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".csv");
  usv::fuzz::accepts([&] { usv::load_trial_csv(path); });
  return 0;
}

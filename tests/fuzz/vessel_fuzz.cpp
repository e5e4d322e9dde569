// Fuzz harness: vessel files (docs/vessel-format.md) through parse_vessel, then the model an
// accepted vessel compiles to.
#include "fuzz_input.hpp"

#include "usv/model.hpp"
#include "usv/vessel.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = usv::fuzz::bytes(data, size);
  usv::fuzz::accepts([&] {
    const usv::VesselSpec vessel = usv::parse_vessel(text, "fuzz.toml");
    usv::compile_model(vessel, usv::WaterSpec{});
  });
  return 0;
}

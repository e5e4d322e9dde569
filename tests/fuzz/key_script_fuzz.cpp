// Fuzz harness: teleop key scripts (docs/teleop.md#scripted-input) through read_key_script, as
// the session reads `--script`; an accepted script's events must be what the reader promises
// (times finite, >= 0 and never decreasing, known keys), and drive the held-key state.
#include "fuzz_input.hpp"
#include "usvviewer/key_script.hpp"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".keys");
  std::vector<usv::viewer::KeyEvent> events;
  if (!usv::fuzz::accepts([&] { events = usv::viewer::read_key_script(path); })) return 0;
  usv::viewer::HeldKeys held;
  double previous = 0;
  for (const usv::viewer::KeyEvent& e : events) {
    const int key = static_cast<int>(e.key);
    if (!std::isfinite(e.sim_time) || e.sim_time < previous || key < 0 ||
        key >= usv::viewer::kNumKeys) {
      std::abort();
    }
    previous = e.sim_time;
    held.apply(e.key, e.down);
    if (held.held(e.key) != e.down || (e.down && !held.active(e.key))) std::abort();
    held.end_action();
  }
  return 0;
}

#pragma once
/// @file keys.hpp
/// The keys of the teleop and the viewer, independent of SDL: their names (as written in key
/// scripts), the timed key events that both the keyboard and a script produce, and the held-key
/// state the controller reads once per action (docs/teleop.md#keys).

#include <array>
#include <optional>
#include <string>

namespace usv::viewer {

enum class Key {
  kUp,      // push: ramp up while held
  kDown,    // push: ramp down faster while held (brake)
  kLeft,    // turn to port while held
  kRight,   // turn to starboard while held
  kSpace,   // pause / resume
  kPeriod,  // one action while paused
  kPlus,    // twice as fast
  kMinus,   // half as fast
  kR,       // teleop: discard the episode and start a new one; view: restart the episode
  kN,       // view: next episode
  kQ,       // quit
  kEscape,  // quit
};
inline constexpr int kNumKeys = 12;

/// The names of the keys in key scripts, in Key order: "up", "down", "left", "right", "space",
/// "period", "plus", "minus", "r", "n", "q", "escape".
const char* key_name(Key key);
/// The key called `name` (exact, lower case), or nothing.
std::optional<Key> parse_key(const std::string& name);

/// A key going down or up at a simulated time [s] (0 at the start of the session).
struct KeyEvent {
  double sim_time = 0;
  Key key = Key::kUp;
  bool down = true;
};

/// Which keys are held, and which went down since the last action. A key pressed and released
/// between two actions still counts as held for the next one, so a short tap is never lost.
class HeldKeys {
 public:
  /// Applies one event (repeats of a held key are no-ops).
  void apply(Key key, bool down);
  /// Held now, or pressed since the last end_action().
  bool active(Key key) const;
  /// Held now.
  bool held(Key key) const { return held_[index(key)]; }
  /// Forgets the presses of the action that is over.
  void end_action();
  /// Releases every key (a window that loses focus gets no key-up events).
  void release_all();

 private:
  static int index(Key key) { return static_cast<int>(key); }
  std::array<bool, kNumKeys> held_{}, pressed_{};
};

}  // namespace usv::viewer

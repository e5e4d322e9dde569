// Key names and the held-key state (usvviewer/keys.hpp).
#include "usvviewer/keys.hpp"

namespace usv::viewer {
namespace {

constexpr const char* kNames[kNumKeys] = {"up",   "down",  "left", "right", "space", "period",
                                          "plus", "minus", "r",    "n",     "q",     "escape"};

}  // namespace

const char* key_name(Key key) { return kNames[static_cast<int>(key)]; }

std::optional<Key> parse_key(const std::string& name) {
  for (int k = 0; k < kNumKeys; ++k) {
    if (name == kNames[k]) return static_cast<Key>(k);
  }
  return std::nullopt;
}

void HeldKeys::apply(Key key, bool down) {
  if (down && !held_[index(key)]) pressed_[index(key)] = true;
  held_[index(key)] = down;
}

bool HeldKeys::active(Key key) const { return held_[index(key)] || pressed_[index(key)]; }

void HeldKeys::end_action() { pressed_.fill(false); }

void HeldKeys::release_all() { held_.fill(false); }

}  // namespace usv::viewer

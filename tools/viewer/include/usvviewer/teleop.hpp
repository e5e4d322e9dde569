#pragma once
/// @file teleop.hpp
/// `usv teleop`: a person drives world 0 of a one-world BatchEnv with the keyboard, one action
/// per 0.1 s of simulated time in real time, as the paper's operator did (Sec. 3.2). Episodes end
/// and reset as in training; each complete one is appended to the demo file at once
/// (docs/teleop.md).

#include "usvviewer/key_ramp.hpp"
#include "usvviewer/session.hpp"

#include "usv/scenario.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace usv::viewer {

struct TeleopOptions {
  ScenarioSpec scenario;
  std::string out;                    // demo file (JSON for .json, binary otherwise)
  std::optional<std::uint64_t> seed;  // unset: 1, or 1 + the largest seed already in the file
  bool successes_only = false;        // keep only the episodes that reach the goal
  int max_episodes = 0;               // > 0: quit after this many saved episodes
  RampSpec ramp;
  SessionOptions session;
};

struct TeleopSummary {
  std::uint64_t seed = 0;
  int loaded = 0;           // episodes in the file before the session
  int saved = 0;            // complete episodes appended
  int dropped = 0;          // complete episodes not kept (--successes-only)
  int discarded = 0;        // incomplete episodes (R, or cut short by quitting)
  int discarded_steps = 0;  // steps of those
  int total = 0;            // episodes in the file now
};

/// Runs the session until the person (or the script) quits; InputError for a bad file, script
/// or display.
TeleopSummary run_teleop(const TeleopOptions& options);

}  // namespace usv::viewer

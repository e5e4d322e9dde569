#pragma once
/// @file key_script.hpp
/// Scripted input for tests and reproducible recordings: a text file of timed key events that
/// the session injects into the window's event queue, so they take the keyboard's own path
/// (docs/teleop.md#scripted-input).
///
/// One event per line, `<sim_time_s> <key> down|up`, times in seconds of simulated time from the
/// start of the session, never decreasing; keys as named by key_name(). `#` starts a comment;
/// blank lines are skipped. Example: `0.0 up down`, `2.5 left down`, `3.0 left up`, `30 q down`.

#include "usvviewer/keys.hpp"

#include <string>
#include <vector>

namespace usv::viewer {

/// Parses script text; InputError "SOURCE:LINE: ..." naming the field and what is wrong (an
/// unknown key, a time that is not a finite number >= 0 or that goes back, a missing or extra
/// field, a state other than down or up).
std::vector<KeyEvent> parse_key_script(const std::string& text, const std::string& source);

/// Reads and parses the file at `path`; InputError if it cannot be read.
std::vector<KeyEvent> read_key_script(const std::string& path);

}  // namespace usv::viewer

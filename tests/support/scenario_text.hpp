#pragma once
// Scenario files as text, for the refusal tests of the scenario and generator readers: a shipped
// file's text, an edit of it, the error its parse gives, and the line a key sits on.

#include "usv/usv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace usv::test {

/// The text of a shipped scenario ("phase1", "open-sea", ...).
inline std::string shipped_text(const std::string& name) {
  std::ifstream in(resolve_scenario_path(name));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// `text` with the first `from` replaced by `to`; a missing `from` fails the test.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

/// The InputError message of parsing `text` as bad.toml, or "" when it parses.
inline std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.toml", USV_SCENARIO_DIR);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

/// The 1-based line of `text` on which `needle` first appears.
inline int line_of(const std::string& text, const std::string& needle) {
  int line = 1;
  for (std::size_t i = 0; i < text.find(needle); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace usv::test

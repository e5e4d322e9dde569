// Tests tools/viewer/src/key_script.cpp: the events of a script, and every mistake refused with
// its file, line and field.
#include "usvviewer/key_script.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace usv::viewer {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_key_script(text, "keys.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(KeyScript, ParsesEventsCommentsAndBlankLines) {
  const std::vector<KeyEvent> events = parse_key_script(
      "# drive\n\n0 up down\n  2.5   left down  # a turn\n2.5 left up\n30 q down\n", "keys.txt");
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].sim_time, 0.0);
  EXPECT_EQ(events[0].key, Key::kUp);
  EXPECT_TRUE(events[0].down);
  EXPECT_EQ(events[1].sim_time, 2.5);
  EXPECT_EQ(events[1].key, Key::kLeft);
  EXPECT_FALSE(events[2].down);
  EXPECT_EQ(events[3].key, Key::kQ);
}

TEST(KeyScript, MistakesNameFileLineAndField) {
  EXPECT_EQ(error_of("0 up down\n1 w down\n"),
            "keys.txt:2: key: unknown key \"w\" (one of up, down, left, right, space, period, "
            "plus, minus, r, n, q, escape)");
  EXPECT_EQ(error_of("1 up down\n0.5 up up\n"),
            "keys.txt:2: time: 0.5 is before the previous event's 1.000000 (times never "
            "decrease)");
  EXPECT_EQ(error_of("\n\n1 up pressed\n"),
            "keys.txt:3: state: \"pressed\" is neither down nor up");
  EXPECT_EQ(error_of("1 up\n"),
            "keys.txt:1: expected \"<sim_time_s> <key> down|up\", got 2 fields");
  EXPECT_EQ(error_of("soon up down\n"), "keys.txt:1: time: \"soon\" is not a finite number >= 0");
  EXPECT_EQ(error_of("-1 up down\n"), "keys.txt:1: time: \"-1\" is not a finite number >= 0");
  EXPECT_EQ(error_of("nan up down\n"), "keys.txt:1: time: \"nan\" is not a finite number >= 0");
  EXPECT_EQ(error_of("1x up down\n"), "keys.txt:1: time: \"1x\" is not a finite number >= 0");
  // a NUL byte ends strtod's string but not the field: "1\0x" is no more a number than "1x"
  // (the message, a C string, ends at the NUL too)
  EXPECT_EQ(error_of(std::string("1\0x up down\n", 12)), "keys.txt:1: time: \"1");
}

TEST(KeyScript, AMissingFileIsRefused) {
  EXPECT_THROW(read_key_script("/nonexistent/keys.txt"), InputError);
}

}  // namespace
}  // namespace usv::viewer

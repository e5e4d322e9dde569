// Tests engine/src/model/vessel_file.cpp: parsing, validation messages, round trip, atomic write.
#include "support/scenes.hpp"
#include "support/scratch_dir.hpp"

#include "usv/error.hpp"
#include "usv/vessel.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace usv {
namespace {

std::string shipped_text() {
  std::ifstream in(USV_DEFAULT_VESSEL);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Replaces the first line that starts with `key` by `replacement` ("" deletes it).
std::string with_line(const std::string& text, const std::string& key,
                      const std::string& replacement) {
  const auto at = text.find("\n" + key);
  EXPECT_NE(at, std::string::npos) << key;
  const auto end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + replacement + (replacement.empty() ? "" : "\n") +
         text.substr(end + 1);
}

std::string error_of(const std::string& text) {
  try {
    parse_vessel(text, "boat.toml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(VesselFile, ShippedFileLoadsWithCalibratedValues) {
  const VesselSpec v = test::usv100();
  EXPECT_EQ(v.name, "USV100");
  EXPECT_DOUBLE_EQ(v.hull.mass, 15.0);
  EXPECT_DOUBLE_EQ(v.hull.length, 1.0);
  EXPECT_EQ(v.trial_approach_speeds.size(), 3u);
  EXPECT_NE(v.provenance.find("usv calibrate"), std::string::npos);
}

TEST(VesselFile, FormatRoundTripsExactly) {
  const VesselSpec v = test::usv100();
  const VesselSpec again = parse_vessel(format_vessel(v), "round trip");
  EXPECT_EQ(format_vessel(again), format_vessel(v));
  EXPECT_DOUBLE_EQ(again.damping.sway_linear, v.damping.sway_linear);
  EXPECT_DOUBLE_EQ(again.jets.max_nozzle_angle, v.jets.max_nozzle_angle);
}

TEST(VesselFile, MissingFieldNamesFileLineAndKey) {
  const std::string message = error_of(with_line(shipped_text(), "mass_kg", ""));
  EXPECT_NE(message.find("boat.toml:"), std::string::npos) << message;
  EXPECT_NE(message.find("hull.mass_kg: missing"), std::string::npos) << message;
}

TEST(VesselFile, WrongTypeIsRejected) {
  const std::string message = error_of(with_line(shipped_text(), "mass_kg", "mass_kg = \"heavy\""));
  EXPECT_NE(message.find("hull.mass_kg: expected a number"), std::string::npos) << message;
}

TEST(VesselFile, NegativeMassIsRejectedWithItsLine) {
  const std::string text = with_line(shipped_text(), "mass_kg", "mass_kg = -15");
  const std::string message = error_of(text);
  // the line number is the line of the offending key
  int line = 1;
  for (std::size_t i = 0; i < text.find("mass_kg = -15"); ++i) line += text[i] == '\n';
  EXPECT_NE(message.find("boat.toml:" + std::to_string(line) + ": hull.mass_kg: value -15 out of"),
            std::string::npos)
      << message;
}

TEST(VesselFile, UnknownKeyIsRejected) {
  const std::string message =
      error_of(with_line(shipped_text(), "mass_kg", "mass_kg = 15\nmas_kg = 15"));
  EXPECT_NE(message.find("hull.mas_kg: unknown key"), std::string::npos) << message;
}

TEST(VesselFile, SyntaxErrorGivesLineAndColumn) {
  const std::string message = error_of("[vessel]\nname = \"x\n");
  EXPECT_NE(message.find("boat.toml:2:"), std::string::npos) << message;
  EXPECT_NE(message.find("TOML syntax error"), std::string::npos) << message;
}

TEST(VesselFile, NonFiniteValueIsRejected) {
  const std::string message = error_of(with_line(shipped_text(), "mass_kg", "mass_kg = nan"));
  EXPECT_NE(message.find("must be finite"), std::string::npos) << message;
}

TEST(VesselFile, UnreadableFileIsNamed) {
  try {
    load_vessel_file("/nonexistent/boat.toml");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/boat.toml: cannot open"),
              std::string::npos);
  }
}

TEST(VesselFile, WriteIsAtomicAndLeavesNoTemporary) {
  const test::ScratchDir scratch;
  const std::filesystem::path& dir = scratch.path();
  const std::string path = (dir / "boat.toml").string();
  write_vessel_file(test::usv100(), path);
  EXPECT_EQ(format_vessel(load_vessel_file(path)), format_vessel(test::usv100()));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "boat.toml");
  }
  // an invalid spec is refused before anything is written
  VesselSpec bad = test::usv100();
  bad.hull.mass = -1;
  EXPECT_THROW(write_vessel_file(bad, (dir / "bad.toml").string()), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.toml"));
}

TEST(VesselFile, OptionalTermsDefaultToOffAndAreWrittenOnlyWhenOn) {
  // A file without the spin-down and stop-speed keys loads with both terms off, and a spec with
  // them off formats without the keys (files written before the terms existed stay valid).
  std::string text = shipped_text();
  for (const char* key : {"spin_down_time_constant_s", "braking_stop_speed_mps"}) {
    if (text.find(std::string("\n") + key) != std::string::npos) text = with_line(text, key, "");
  }
  VesselSpec v = parse_vessel(text, "boat.toml");
  EXPECT_EQ(v.jets.spin_down_time_constant, 0.0);
  EXPECT_EQ(v.trial_stop_speed, 0.0);
  EXPECT_EQ(format_vessel(v).find("spin_down_time_constant_s"), std::string::npos);
  EXPECT_EQ(format_vessel(v).find("braking_stop_speed_mps"), std::string::npos);
  v.jets.spin_down_time_constant = 0.4;
  v.trial_stop_speed = 0.05;
  const VesselSpec again = parse_vessel(format_vessel(v), "round trip");
  EXPECT_DOUBLE_EQ(again.jets.spin_down_time_constant, 0.4);
  EXPECT_DOUBLE_EQ(again.trial_stop_speed, 0.05);
}

TEST(VesselFile, OptionalTermsOutOfRangeAreRejected) {
  std::string text = shipped_text();
  for (const char* key : {"spin_down_time_constant_s", "braking_stop_speed_mps"}) {
    if (text.find(std::string("\n") + key) != std::string::npos) text = with_line(text, key, "");
  }
  std::string message = error_of(with_line(
      text, "time_constant_s", "time_constant_s = 0.023\nspin_down_time_constant_s = -1"));
  EXPECT_NE(message.find("jets.spin_down_time_constant_s: value -1 out of"), std::string::npos)
      << message;
  message = error_of(text + "braking_stop_speed_mps = 2\n");
  EXPECT_NE(message.find("trials.braking_stop_speed_mps: value 2 out of"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace usv

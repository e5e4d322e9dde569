#pragma once
// Helpers of the plot tests: scratch folders, reading files back, and counting what cairo wrote
// into an SVG (one <path> per stroke or fill, one <g style="fill:..."> group per text string).

#include "support/scratch_dir.hpp"
#include "usvplot/color.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace usv::plot::testing {

using usv::test::ScratchDir;

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

/// A colour as cairo's SVG surface writes it: "rgb(12.156863%,46.666667%,70.588235%)", with
/// trailing zeros dropped ("100%", "69%").
inline std::string svg_rgb(const Color& c) {
  auto percent = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%f", v * 100);
    std::string s = buffer;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s + "%";
  };
  return "rgb(" + percent(c.r) + "," + percent(c.g) + "," + percent(c.b) + ")";
}

/// Series lines: strokes with round caps in `color` (legend swatches and the frame use butt
/// or square caps).
inline int line_paths(const std::string& svg, const Color& color) {
  return count(svg, "stroke-linecap:round;stroke-linejoin:round;stroke:" + svg_rgb(color) + ";");
}

/// Bands: fills in `color` at the band opacity 0.2 (the legend swatch uses 0.25).
inline int band_paths(const std::string& svg, const Color& color) {
  return count(svg, "fill:" + svg_rgb(color) + ";fill-opacity:0.2;");
}

/// Text strings drawn in black: cairo groups the glyphs of each string under one style.
inline int black_texts(const std::string& svg) {
  return count(svg, "<g style=\"fill:rgb(0%,0%,0%);fill-opacity:1;\">");
}

/// Width and height of a PNG, from its IHDR chunk.
inline std::pair<int, int> png_size(const std::string& png) {
  EXPECT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

}  // namespace usv::plot::testing

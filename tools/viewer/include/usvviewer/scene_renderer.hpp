#pragma once
/// @file scene_renderer.hpp
/// Draws a Frame with cairo into a pixel image: the scene from above on the left, the lidar
/// features, the action and the reward terms of the step on the right. The window shows the
/// image; save_png writes it as a screenshot. Nothing here needs a display.

#include "usvviewer/frame.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::viewer {

/// Pixels, row-major, each a native-endian 32-bit 0xAARRGGBB (cairo's ARGB32, SDL's ARGB8888),
/// opaque.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  // (height x width)
};

/// The size of the images render_frame draws [px].
inline constexpr int kImageWidth = 1120;
inline constexpr int kImageHeight = 720;

/// Draws `frame` into `image` (resized to kImageWidth x kImageHeight on first use).
void render_frame(const Frame& frame, Image& image);

/// Writes `image` to `path` as PNG, atomically; InputError for another extension than ".png"
/// or a path that cannot be written.
void save_png(const Image& image, const std::string& path);

}  // namespace usv::viewer

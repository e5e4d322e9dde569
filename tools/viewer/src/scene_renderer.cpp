// The viewer's picture (usvviewer/scene_renderer.hpp): the scene from above and the side panel
// (drawing.hpp), and the PNG screenshot.
#include "usvviewer/scene_renderer.hpp"

#include "drawing.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <algorithm>
#include <cairo.h>
#include <cctype>
#include <filesystem>

namespace usv::viewer {

using namespace draw;

void render_frame(const Frame& frame, Image& image) {
  image.width = kImageWidth;
  image.height = kImageHeight;
  image.pixels.resize(static_cast<std::size_t>(kImageWidth) * kImageHeight);
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(image.pixels.data()), CAIRO_FORMAT_ARGB32, kImageWidth,
      kImageHeight, kImageWidth * 4);
  cairo_t* cr = cairo_create(surface);
  // the scene, clipped to its square; then the panel
  const SceneMap m = scene_map(frame);
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, kSceneSize, kSceneSize);
  cairo_clip(cr);
  draw_arena(cr, frame, m);
  draw_goal(cr, frame, m);
  draw_track(cr, frame, m);
  draw_lidar(cr, frame, m);
  draw_obstacles(cr, frame, m);
  draw_hull(cr, frame, m);
  cairo_restore(cr);
  draw_panel(cr, frame);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
}

void save_png(const Image& image, const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".png") {
    throw InputError(path + ": a screenshot is a PNG file (extension .png)");
  }
  // cairo reads the pixels in place; nothing writes through the cast
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.pixels.data())),
      CAIRO_FORMAT_ARGB32, image.width, image.height, image.width * 4);
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(
      surface,
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &bytes);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw InputError(path + ": cannot encode the screenshot: " + cairo_status_to_string(status));
  }
  write_file_atomic(path, bytes);
}

}  // namespace usv::viewer

#pragma once
/// @file window.hpp
/// An SDL2 window that shows Images and turns keyboard events into Key events. Scripted events
/// are pushed into the same SDL event queue (inject), so they reach the session through the very
/// code a keyboard's do. SDL stays inside window.cpp.

#include "usvviewer/keys.hpp"
#include "usvviewer/scene_renderer.hpp"

#include <functional>
#include <memory>
#include <string>

namespace usv::viewer {

class Window {
 public:
  /// Opens a window of `width` x `height` pixels on the display (X11 or Wayland, SDL's choice;
  /// $DISPLAY for X). InputError naming SDL's reason if there is none.
  Window(const std::string& title, int width, int height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Shows `image` (of the window's size).
  void show(const Image& image);
  /// Delivers every pending key event, in order, to `on_key(key, down)`; key repeats are not
  /// events. Returns false once the window has been closed. When the window loses the keyboard
  /// focus, every key is released (on_key(key, false)) unless `keep_keys_on_focus_loss`.
  bool poll(const std::function<void(Key, bool)>& on_key, bool keep_keys_on_focus_loss = false);
  /// Queues a key event as the keyboard would, for the next poll().
  void inject(Key key, bool down);
  /// SDL's video driver ("x11", "wayland", ...).
  std::string driver() const;

  struct Impl;  // public for window.cpp's helpers only

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace usv::viewer

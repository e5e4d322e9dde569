# usv_viewer: the interactive teleop and the replay viewer (docs/teleop.md). The scene is drawn
# with cairo into an image that an SDL2 window shows (Debian 12: libsdl2-dev); the key ramp, the
# key-script reader and the demo recorder need no display.
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)

add_library(usv_viewer STATIC
  src/keys.cpp
  src/key_ramp.cpp
  src/key_script.cpp
  src/demo_recorder.cpp
  src/frame.cpp
  src/scene_renderer.cpp
  src/scene_drawing.cpp
  src/panel_drawing.cpp
  src/window.cpp
  src/pacer.cpp
  src/session.cpp
  src/teleop.cpp
  src/view.cpp
  src/chart_frame.cpp
  src/replay_view.cpp
)
add_library(usv::viewer ALIAS usv_viewer)
target_include_directories(usv_viewer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(usv_viewer PUBLIC usv::engine usv::rl
                                 PRIVATE usv::io usv::plot PkgConfig::CAIRO PkgConfig::SDL2 usv::build_flags)

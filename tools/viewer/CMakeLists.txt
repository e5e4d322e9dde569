# usv_viewer_keys: the key names, the held-key state and the key-script reader, without SDL or
# cairo, so the tests build it even without the tools (the key_script fuzz harness, tests/fuzz).
add_library(usv_viewer_keys STATIC src/keys.cpp src/key_script.cpp)
add_library(usv::viewer_keys ALIAS usv_viewer_keys)
target_include_directories(usv_viewer_keys
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The engine for usv::InputError only.
target_link_libraries(usv_viewer_keys PUBLIC usv::engine PRIVATE usv::build_flags)
if(NOT USV_BUILD_TOOLS)
  return()
endif()

# usv_viewer: the interactive teleop and the replay viewer (docs/teleop.md). The scene is drawn
# with cairo into an image that an SDL2 window shows (Debian 12: libsdl2-dev); the key ramp and
# the demo recorder need no display either.
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)

add_library(usv_viewer STATIC
  src/key_ramp.cpp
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
target_link_libraries(usv_viewer PUBLIC usv::engine usv::rl usv::viewer_keys
                                 PRIVATE usv::io usv::plot PkgConfig::CAIRO PkgConfig::SDL2 usv::build_flags)

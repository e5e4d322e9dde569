# usv_plot: charts (lines with bands, grouped bars, heat maps, top-down scenes) drawn with cairo
# into SVG or PNG, and the learning curves of `usv train` runs.
add_library(usv_plot STATIC
  src/color.cpp
  src/ticks.cpp
  src/canvas.cpp
  src/axes.cpp
  src/line_chart.cpp
  src/bar_chart.cpp
  src/heat_map.cpp
  src/scene.cpp
  src/figure.cpp
  src/csv_table.cpp
  src/curves.cpp
  src/reward_curve.cpp
)
add_library(usv::plot ALIAS usv_plot)
target_include_directories(usv_plot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The engine for usv::InputError and usv::write_file_atomic only; cairo stays private.
target_link_libraries(usv_plot PUBLIC usv::engine PRIVATE usv::io PkgConfig::CAIRO usv::build_flags)

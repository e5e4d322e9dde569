# usv_plot_curves: numeric CSV files read strictly (metrics.csv) and the learning curves made
# from them, without cairo, so the tests build it even without the tools (the plot_csv fuzz
# harness, tests/fuzz).
add_library(usv_plot_curves STATIC src/csv_table.cpp src/curves.cpp)
add_library(usv::plot_curves ALIAS usv_plot_curves)
target_include_directories(usv_plot_curves
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# The engine for usv::InputError only.
target_link_libraries(usv_plot_curves PUBLIC usv::engine PRIVATE usv::build_flags)
if(NOT USV_BUILD_TOOLS)
  return()
endif()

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
  src/reward_curve.cpp
)
add_library(usv::plot ALIAS usv_plot)
target_include_directories(usv_plot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The engine for usv::InputError and usv::write_file_atomic only; cairo stays private.
target_link_libraries(usv_plot PUBLIC usv::engine usv::plot_curves
                               PRIVATE usv::io PkgConfig::CAIRO usv::build_flags)

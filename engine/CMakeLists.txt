# Reading user files and writing results (usv::io) sit below the engine.
add_subdirectory(io)

add_library(usv_engine
  src/model/compile_model.cpp src/model/vessel_file.cpp src/model/water.cpp
  src/state/state.cpp
  src/dynamics/step.cpp src/dynamics/wave_field.cpp src/dynamics/wave_forces.cpp
  src/trials/braking.cpp src/trials/turning.cpp src/trials/calibration.cpp
  src/trials/calibration_problem.cpp src/trials/cross_validation.cpp src/trials/identifiability.cpp
  src/trials/trial_data.cpp
  src/scenario/scenario_file.cpp src/scenario/realism_file.cpp src/scenario/scenario_paths.cpp
  src/scenario/generator_file.cpp src/scenario/water_file.cpp src/scenario/traffic_file.cpp
  src/colregs/classify.cpp src/colregs/encounter.cpp src/colregs/score.cpp
  src/traffic/traffic_draw.cpp src/traffic/traffic_motion.cpp
  src/env/env_sensors.cpp src/env/env_timing.cpp src/env/env_traffic.cpp src/env/env_pilots.cpp
  src/env/analysis.cpp src/env/batch_env.cpp src/env/compile_env.cpp src/env/world_variants.cpp
  src/env/env_spec.cpp src/env/episode.cpp src/env/observe.cpp src/env/env_memory.cpp
  src/env/chart_worlds.cpp
  src/collision/shapes.cpp
  src/sensors/lidar.cpp src/sensors/obstacle_memory.cpp src/sensors/lidar_box2d.cpp
  src/tasks/resets.cpp src/tasks/layout.cpp src/tasks/layout_feasibility.cpp
  src/tasks/layout_structures.cpp
  src/geometry/ray.cpp
  src/util/memory.cpp
  # chart scenes: a chart's obstacles as one static scene behind a uniform grid, the lidar and
  # hull contact against it (docs/environment.md#chart-scenes)
  src/scene/static_scene.cpp src/scene/scene_lidar.cpp src/scene/scene_contact.cpp
  src/scene/scene_episode.cpp src/scene/chart_draws.cpp src/scene/chart_scenario.cpp
  src/scene/tile_clip.cpp
  # charts: kilometre maps, their polygons and generators (docs/chart-format.md)
  src/chart/chart_file.cpp src/chart/chart_obstacle.cpp src/chart/chart_writer.cpp
  src/chart/uncharted_file.cpp src/chart/uncharted_draw.cpp src/chart/placement.cpp
  src/chart/polygon.cpp src/chart/polygon_decompose.cpp src/chart/random_chart.cpp
  src/chart/harbour_chart.cpp
)
add_library(usv::engine ALIAS usv_engine)
target_include_directories(usv_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# No public header needs Eigen or OpenMP: they are the engine's own (its private headers give them
# to what reaches those headers, usv_engine_private below).
target_link_libraries(usv_engine
  PRIVATE usv::build_flags usv::io Eigen3::Eigen OpenMP::OpenMP_CXX fcl box2d::box2d)
# Tests reach the private headers, as Box2D's do (docs/style.md#layout).
add_library(usv_engine_private INTERFACE)
target_include_directories(usv_engine_private INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(usv_engine_private INTERFACE usv::engine usv::io Eigen3::Eigen
                                                   OpenMP::OpenMP_CXX)
# The wave kernel is ~80 % of a Level II step. Fused multiply-adds there are still bitwise
# reproducible for any thread count or batch size (every world runs the same lane code of the
# same binary); they only make results depend on the ISA, which -march=native does anyway.
set_source_files_properties(src/dynamics/wave_forces.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=fast SKIP_PRECOMPILE_HEADERS ON
                            SKIP_UNITY_BUILD_INCLUSION ON)
# The standard library parsed once per build rather than once per file (docs/architecture.md#build)
if(USV_PCH)
  target_precompile_headers(usv_engine PRIVATE <algorithm> <array> <cmath> <cstdint> <cstring>
                            <memory> <string> <vector>)
endif()

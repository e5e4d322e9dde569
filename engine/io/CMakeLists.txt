# usv_io: reading user files and writing results, below the engine: the strict TOML field reader
# (usv/toml_fields.hpp, the only header that includes toml++) and atomic file writes
# (usv/files.hpp). The engine, rl and tools link it; nothing here knows a vessel or a scenario.
add_library(usv_io
  src/toml_fields.cpp
  src/files.cpp
)
add_library(usv::io ALIAS usv_io)
target_include_directories(usv_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# InputError (usv/error.hpp, header-only) is the engine's error type for every bad input.
target_include_directories(usv_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(usv_io PUBLIC tomlplusplus::tomlplusplus PRIVATE usv::build_flags)

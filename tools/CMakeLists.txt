add_executable(usv
  usv/main.cpp
)
target_link_libraries(usv PRIVATE usv::engine usv::build_flags CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(usv PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

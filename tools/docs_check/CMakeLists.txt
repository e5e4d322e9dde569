# usv_docs_check: the checks that keep the docs from drifting from the tree and from the `usv`
# program (docs/reliability.md#documentation), and `docs_check`, which CTest runs on the checkout.
add_library(usv_docs_check STATIC
  src/problem.cpp
  src/repository.cpp
  src/slug.cpp
  src/markdown.cpp
  src/path_tokens.cpp
  src/source_comments.cpp
  src/links.cpp
  src/paths.cpp
  src/cli_help.cpp
  src/cli_docs.cpp
)
add_library(usv::docs_check ALIAS usv_docs_check)
target_include_directories(usv_docs_check PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(usv_docs_check PRIVATE usv::build_flags)

add_executable(docs_check src/main.cpp)
target_link_libraries(docs_check PRIVATE usv::docs_check usv::build_flags CLI11::CLI11)
set_target_properties(docs_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

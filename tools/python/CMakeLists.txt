# The optional Python module `usv` (docs/python.md): a zero-copy Gymnasium-style vector env and
# the deployable policy, on pybind11 and NumPy from Debian 12 (pybind11-dev, python3-dev,
# python3-numpy). Skipped, with a status line, when either is missing.

# Debian's interpreter by default: its numpy and pybind11 are the Debian packages the module is
# built against (an interpreter earlier on PATH, e.g. a pyenv shim, may have neither).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "usv Python module: skipped (needs pybind11-dev, python3-dev, python3-numpy)")
  return()
endif()
message(STATUS "usv Python module: ${Python3_EXECUTABLE} ${Python3_VERSION}, "
               "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}")

# The engine and the learner are static libraries linked into a shared object.
set_target_properties(usv_io usv_engine usv_rl PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(usv_python MODULE NO_EXTRAS module.cpp arrays.cpp spec_binding.cpp vector_env.cpp
                    vector_env_binding.cpp policy_binding.cpp)
target_link_libraries(usv_python PRIVATE usv::engine usv::rl usv::build_flags)
target_compile_definitions(usv_python PRIVATE USV_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}")
# the static libraries' symbols stay inside the module: calls among them bind directly
target_link_options(usv_python PRIVATE -Wl,--exclude-libs,ALL)
# build/python/usv.cpython-*.so: `PYTHONPATH=build/python python3 -c "import usv"`
set_target_properties(usv_python PROPERTIES OUTPUT_NAME usv LIBRARY_OUTPUT_DIRECTORY
                                            ${PROJECT_BINARY_DIR}/python)
set(USV_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the usv module, relative to the prefix")
install(TARGETS usv_python LIBRARY DESTINATION ${USV_PYTHON_INSTALL_DIR})

set(USV_PYTHON_FOUND ON PARENT_SCOPE)
set(USV_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

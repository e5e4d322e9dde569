// The optional Python module `usv` (docs/python.md): the engine's vector env and the deployable
// policy for users' own learners.
#include "bindings.hpp"

#include "usv/error.hpp"
#include "usv/memory.hpp"

#include <exception>
#include <new>
#include <stdexcept>
#include <string>

PYBIND11_MODULE(usv, m) {
  namespace py = pybind11;
  m.doc() =
      "Batched USV worlds for your own learners: VectorEnv (Gymnasium vector-env semantics, "
      "zero-copy NumPy views), Policy (the deployable actor), describe (the env spec). "
      "See docs/python.md.";
  // the engine's input errors keep their message (file, line, key); a ValueError to callers
  // that catch those
  py::register_exception<usv::InputError>(m, "InputError", PyExc_ValueError);
  // an allocation that the estimates (usv/memory.hpp) let through and the machine could not
  // give: Python's MemoryError, saying what is left, in place of pybind11's bare "std::bad_alloc"
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, usv::out_of_memory_message().c_str());
    }
  });
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    // Python's own message ("initialization failed") would not say which interpreter lacks it
    throw std::runtime_error("usv needs NumPy, which " +
                             py::module_::import("sys").attr("executable").cast<std::string>() +
                             " cannot import (" + e.what() +
                             "); the module was built for " USV_PYTHON_EXECUTABLE
                             " with Debian's python3-numpy (docs/python.md#set-up)");
  }
  usv::python::bind_spec(m);
  usv::python::bind_vector_env(m);
  usv::python::bind_policy(m);
}

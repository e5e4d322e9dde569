// The optional Python module `usv` (docs/python.md): the engine's vector env and the deployable
// policy for users' own learners.
#include "bindings.hpp"

#include "usv/error.hpp"

PYBIND11_MODULE(usv, m) {
  namespace py = pybind11;
  m.doc() =
      "Batched USV worlds for your own learners: VectorEnv (Gymnasium vector-env semantics, "
      "zero-copy NumPy views), Policy (the deployable actor), describe (the env spec). "
      "See docs/python.md.";
  // the engine's input errors keep their message (file, line, key); a ValueError to callers
  // that catch those
  py::register_exception<usv::InputError>(m, "InputError", PyExc_ValueError);
  usv::python::bind_spec(m);
  usv::python::bind_vector_env(m);
  usv::python::bind_policy(m);
}

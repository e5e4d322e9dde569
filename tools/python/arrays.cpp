// NumPy views of engine buffers (arrays.hpp).
#include "arrays.hpp"

#include <string>

namespace usv::python {

namespace {

void make_readonly(py::array& view) {
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

}  // namespace

py::array readonly_bool_view(const unsigned char* data, py::ssize_t n, const py::handle& owner) {
  py::array view(py::dtype("?"), {n}, {}, data, owner);
  make_readonly(view);
  return view;
}

py::array readonly_struct_view(const void* data, py::ssize_t n, const py::dtype& dtype,
                               const py::handle& owner) {
  py::array view(dtype, {n}, {}, data, owner);
  make_readonly(view);
  return view;
}

std::string shape_string(const py::array& array) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < array.ndim(); ++k) {
    s += (k ? ", " : "") + std::to_string(array.shape(k));
  }
  return s + (array.ndim() == 1 ? ",)" : ")");
}

}  // namespace usv::python

#pragma once
// NumPy views of engine buffers (docs/python.md#buffers-and-their-lifetime): arrays that point
// into memory the engine owns, kept alive by `owner` (the array's base), never copied.

#include <cstddef>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

namespace usv::python {

namespace py = pybind11;

/// A read-only C-contiguous view of `data` with `shape`, whose base is `owner`.
template <class T>
py::array readonly_view(const T* data, std::vector<py::ssize_t> shape, const py::handle& owner) {
  py::array view(py::dtype::of<T>(), std::move(shape), {}, data, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

/// The same for a byte buffer of 0/1 values, viewed as numpy.bool_ (one byte each).
py::array readonly_bool_view(const unsigned char* data, py::ssize_t n, const py::handle& owner);

/// A read-only view of `n` structs of `dtype` (itemsize = the struct's size) at `data`.
py::array readonly_struct_view(const void* data, py::ssize_t n, const py::dtype& dtype,
                               const py::handle& owner);

/// Shape as a Python tuple, for messages: "(4096, 2)".
std::string shape_string(const py::array& array);

}  // namespace usv::python

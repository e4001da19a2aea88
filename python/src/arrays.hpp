#pragma once
// The checks of numpy inputs of the Python module: an ndarray of the expected dtype, C-contiguous,
// of the expected shape; a TypeError or ValueError naming the argument otherwise (never a silent
// conversion or copy of a float array).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rollkin_py {
namespace py = pybind11;

inline std::string type_name(const py::handle& obj) {
  return py::str(obj.get_type().attr("__name__")).cast<std::string>();
}
inline std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}
inline std::string dtype_of(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

/// `obj` as an ndarray, or a TypeError naming `name`.
inline py::array as_ndarray(const py::handle& obj, const char* name) {
  if (!py::isinstance<py::array>(obj))
    throw py::type_error(std::string(name) + ": expected a numpy.ndarray, got " + type_name(obj) +
                         " (use numpy.asarray(..., dtype=...) first)");
  return py::reinterpret_borrow<py::array>(obj);
}

/// A float input of dtype S, C-contiguous, shape (rows, cols...) (rows < 0: any; a cols entry of 0
/// means "this dimension absent", i.e. a 1-D array); TypeError / ValueError otherwise.
template <class S>
py::array_t<S> float_input(const py::handle& obj, const char* name, py::ssize_t rows, std::vector<py::ssize_t> shapes_ok,
                           const char* expected) {
  py::array a = as_ndarray(obj, name);
  if (!py::isinstance<py::array_t<S>>(a))
    throw py::type_error(std::string(name) + ": dtype " + dtype_of(a) + ", expected " +
                         py::str(py::dtype::of<S>()).cast<std::string>() +
                         " like the positions (no silent conversion: use .astype())");
  bool shape_ok = false;
  for (py::ssize_t cols : shapes_ok) {
    if (cols == 0) shape_ok |= a.ndim() == 1 && (rows < 0 || a.shape(0) == rows);
    else shape_ok |= a.ndim() == 2 && (rows < 0 || a.shape(0) == rows) && a.shape(1) == cols;
  }
  if (!shape_ok)
    throw py::value_error(std::string(name) + ": shape " + shape_of(a) + ", expected " + expected +
                          (rows >= 0 ? " with " + std::to_string(rows) + " rows" : std::string()));
  if (!(a.flags() & py::array::c_style))
    throw py::value_error(std::string(name) +
                          ": not C-contiguous (a slice or a transpose?): pass numpy.ascontiguousarray(" +
                          name + "), the module does not copy silently");
  return py::reinterpret_borrow<py::array_t<S>>(a);
}

/// An integer input (any integer dtype) of shape (rows, cols), copied to int64 (it is range-checked
/// anyway); TypeError for a non-integer dtype, ValueError for another shape.
inline py::array_t<std::int64_t> integer_input(const py::handle& obj, const char* name, py::ssize_t rows,
                                               py::ssize_t cols) {
  py::array a = as_ndarray(obj, name);
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + ": dtype " + dtype_of(a) + ", expected an integer dtype");
  if (a.ndim() != 2 || a.shape(1) != cols || (rows >= 0 && a.shape(0) != rows))
    throw py::value_error(std::string(name) + ": shape " + shape_of(a) + ", expected (" +
                          (rows >= 0 ? std::to_string(rows) : std::string("M")) + ", " + std::to_string(cols) + ")");
  return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
}

/// A small D × D matrix (a periodic cell or its rate), any real dtype, as doubles.
inline std::vector<double> small_matrix(const py::handle& obj, const char* name, int d) {
  py::array a = as_ndarray(obj, name);
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + ": dtype " + dtype_of(a) + ", expected a real dtype");
  if (a.ndim() != 2 || a.shape(0) != d || a.shape(1) != d)
    throw py::value_error(std::string(name) + ": shape " + shape_of(a) + ", expected (" + std::to_string(d) +
                          ", " + std::to_string(d) + ") (the cell vectors as columns)");
  auto m = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  std::vector<double> out(m.data(), m.data() + d * d);
  for (double x : out)
    if (!(x - x == 0.0)) throw py::value_error(std::string(name) + ": contains NaN or Inf");
  return out;
}

}  // namespace rollkin_py

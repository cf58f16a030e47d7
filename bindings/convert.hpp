// Argument conversion for the bindings: numpy in, fixed-size Eigen out, with a ValueError that
// names the argument for a wrong shape or a non-finite entry. Runs with the GIL held.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "antisway/types.hpp"

namespace antisway::py_convert {

namespace py = pybind11;

template <int N>
Eigen::Matrix<double, N, 1> vector_arg(const py::handle& obj, const char* name, bool require_finite = true) {
  py::array_t<double, py::array::c_style | py::array::forcecast> arr;
  try {
    arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
    arr = py::array_t<double, py::array::c_style | py::array::forcecast>();
  }
  if (!arr) throw py::value_error(std::string(name) + " must be a sequence of " + std::to_string(N) + " numbers");
  if (arr.ndim() != 1 || arr.shape(0) != N) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < arr.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(arr.shape(i));
    shape += arr.ndim() == 1 ? ",)" : ")";
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(N) + ",), got " + shape);
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = arr.at(i);
  if (require_finite && !v.allFinite())
    throw py::value_error(std::string(name) + " must be finite, got a non-finite entry");
  return v;
}

// Column vector -> 1-D numpy array (a copy; these are small).
template <int N>
py::array_t<double> to_numpy(const Eigen::Matrix<double, N, 1>& v) {
  py::array_t<double> out(N);
  auto r = out.mutable_unchecked<1>();
  for (int i = 0; i < N; ++i) r(i) = v[i];
  return out;
}

template <int R, int C>
py::array_t<double> to_numpy(const Eigen::Matrix<double, R, C>& m) {
  py::array_t<double> out({R, C});
  auto r = out.mutable_unchecked<2>();
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) r(i, j) = m(i, j);
  return out;
}

}  // namespace antisway::py_convert

#pragma once
// What the sources of the extension metree._metree share (docs/python.md). The extension hands plain
// Python values to the package python/metree: numbers as doubles and exact strings "p/q", arrays as
// bytearrays of native doubles and 64-bit integers that the package wraps with numpy.frombuffer, so
// that the extension depends on no numpy version (the buffer protocol is Python's own).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "metree/kernel/mesh.hpp"
#include "metree/kernel/number.hpp"
#include "metree/pipeline.hpp"

namespace metree::python {

namespace py = pybind11;

void bind_check(py::module_& module);
void bind_mesh(py::module_& module);
void bind_device(py::module_& module);

/// The values as one bytearray in native byte order (numpy.frombuffer reads it without a copy).
template <class T>
py::bytearray to_bytes(std::span<const T> values) {
  return py::bytearray(reinterpret_cast<const char*>(values.data()), values.size_bytes());
}
template <class T>
py::bytearray to_bytes(const std::vector<T>& values) {
  return to_bytes(std::span<const T>(values));
}

/// `value` both ways: dict[key] its nearest double, dict[key + "_exact"] its exact text.
void set_rational(py::dict& dict, const std::string& key, const Rational& value);

/// meshio's names of the cell types: "tetra", "pyramid", "wedge", "hexahedron".
const char* meshio_name(Cell_type type);

/// A checked mesh as plain values for the package's Report (check.cpp): every finding, the region
/// summaries, the checkers' raw counts and, as "json", the text of `metree check --json`.
py::dict report_dict(const std::string& name, const pipeline::Check_file_result& result);

/// A point as three exact strings, and as three doubles.
py::tuple exact_point(const Rational_point& point);
py::tuple double_point(const Rational_point& point);

}  // namespace metree::python

// The extension metree._metree (docs/python.md): metree's exceptions as Python's, and the bindings of
// check.cpp, mesh.cpp and device.cpp. The package python/metree is its only client.
#include <exception>

#include "bindings.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/version.hpp"

namespace metree::python {
namespace {

/// Python's classes for metree's exceptions (docs/cli.md, "Exit statuses"): Error, and below it
/// InputError (also a ValueError: exit status 3), LimitError (4), IoError (an OSError: 5) and
/// InternalError (a RuntimeError: 6). Created once; the module is never unloaded.
struct Exception_classes {
  PyObject* error = nullptr;
  PyObject* input = nullptr;
  PyObject* limit = nullptr;
  PyObject* io = nullptr;
  PyObject* internal = nullptr;
};

PyObject* new_exception(py::module_& module, const char* name, PyObject* base, PyObject* other_base, const char* doc) {
  const std::string qualified = std::string("metree.") + name;
  py::object bases = other_base ? py::object(py::make_tuple(py::handle(base), py::handle(other_base))) : py::reinterpret_borrow<py::object>(base);
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  module.add_object(name, py::handle(type));  // the module's reference; `type` keeps ours
  return type;
}

Exception_classes add_exceptions(py::module_& module) {
  Exception_classes c;
  c.error = new_exception(module, "Error", PyExc_Exception, nullptr, "Every error metree raises.");
  c.input = new_exception(module, "InputError", c.error, PyExc_ValueError,
                          "The input is wrong; the message says what and where (file:line: error[CODE]: ...).");
  c.limit = new_exception(module, "LimitError", c.error, PyExc_RuntimeError,
                          "A limit was reached; the message names it, its value and the option that raises it.");
  c.io = new_exception(module, "IoError", c.error, PyExc_OSError, "A file or directory could not be read or written.");
  c.internal = new_exception(module, "InternalError", c.error, PyExc_RuntimeError,
                             "An invariant of metree failed: a bug in metree, never the caller's fault.");
  return c;
}

}  // namespace

void set_rational(py::dict& dict, const std::string& key, const Rational& value) {
  dict[py::str(key)] = value.get_d();
  dict[py::str(key + "_exact")] = to_exact_string(value);
}

py::tuple exact_point(const Rational_point& point) {
  return py::make_tuple(to_exact_string(point[0]), to_exact_string(point[1]), to_exact_string(point[2]));
}

py::tuple double_point(const Rational_point& point) {
  return py::make_tuple(point[0].get_d(), point[1].get_d(), point[2].get_d());
}

}  // namespace metree::python

PYBIND11_MODULE(_metree, module) {
  namespace python = metree::python;
  module.doc() = "metree's compiled core; use the package metree (docs/python.md).";
  module.attr("version") = metree::version_string;
  static const python::Exception_classes classes = python::add_exceptions(module);
  python::py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const metree::Input_error& e) {
      PyErr_SetString(classes.input, e.what());
    } catch (const metree::Limit_error& e) {
      PyErr_SetString(classes.limit, e.what());
    } catch (const metree::Io_error& e) {
      PyErr_SetString(classes.io, e.what());
    } catch (const metree::Internal_error& e) {
      PyErr_SetString(classes.internal, e.what());
    }
  });
  python::bind_check(module);
  python::bind_mesh(module);
  python::bind_device(module);
}

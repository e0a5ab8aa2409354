// metree.read_device (docs/python.md): a device file read and validated as `metree fit` reads it
// (pipeline::read_pipeline_input), handed out as plain data: every region with its shape and its
// boundary polyhedron, the contacts, the [refinement] and [[doping]] tables. Every number both ways:
// its nearest double under a key, its exact text under key + "_exact".
#include <variant>

#include "bindings.hpp"

namespace metree::python {
namespace {

py::dict location_dict(const geometry::Source_location& location) {
  py::dict out;
  out["file"] = location.file;
  out["line"] = location.line;
  out["column"] = location.column;
  return out;
}

void set_point(py::dict& dict, const std::string& key, const Rational_point& point) {
  dict[py::str(key)] = double_point(point);
  dict[py::str(key + "_exact")] = exact_point(point);
}

void set_none(py::dict& dict, const std::string& key) {
  dict[py::str(key)] = py::none();
  dict[py::str(key + "_exact")] = py::none();
}

void set_optional(py::dict& dict, const std::string& key, const std::optional<Rational>& value) {
  if (value) set_rational(dict, key, *value);
  else set_none(dict, key);
}

void set_optional_point(py::dict& dict, const std::string& key, const std::optional<Rational_point>& point) {
  if (point) set_point(dict, key, *point);
  else set_none(dict, key);
}

py::dict lengths_dict(const geometry::Axis_lengths& lengths) {
  py::dict out;
  py::list doubles, exact;
  for (const auto& length : lengths) {
    doubles.append(length ? py::object(py::float_(length->get_d())) : py::object(py::none()));
    exact.append(length ? py::object(py::str(to_exact_string(*length))) : py::object(py::none()));
  }
  out["lengths"] = doubles;
  out["lengths_exact"] = exact;
  return out;
}

py::dict limits_dict(const geometry::Size_limits& limits) {
  py::dict out;
  out["max_size"] = lengths_dict(limits.max_size);
  out["min_size"] = lengths_dict(limits.min_size);
  return out;
}

/// The shape as the file wrote it: {"kind": "box" | "extrusion" | "polyhedron", ...}.
py::dict shape_dict(const geometry::Region_shape& shape) {
  py::dict out;
  if (const auto* box = std::get_if<geometry::Box_shape>(&shape)) {
    out["kind"] = "box";
    set_point(out, "min", box->min);
    set_point(out, "max", box->max);
  } else if (const auto* extrusion = std::get_if<geometry::Extrusion_shape>(&shape)) {
    out["kind"] = "extrusion";
    out["axis"] = extrusion->axis;
    set_rational(out, "from", extrusion->from);
    set_rational(out, "to", extrusion->to);
    py::list doubles, exact;
    for (const auto& p : extrusion->polygon) {
      doubles.append(py::make_tuple(p[0].get_d(), p[1].get_d()));
      exact.append(py::make_tuple(to_exact_string(p[0]), to_exact_string(p[1])));
    }
    out["polygon"] = doubles;
    out["polygon_exact"] = exact;
  } else {
    out["kind"] = "polyhedron";
  }
  return out;
}

py::dict region_dict(const geometry::Region& region) {
  py::dict out;
  out["name"] = region.name;
  out["material"] = region.material;
  out["shape"] = shape_dict(region.shape);
  const geometry::Region_polyhedron polyhedron = geometry::boundary(region.shape);
  py::list doubles, exact;
  for (const Rational_point& p : polyhedron.vertices) {
    doubles.append(double_point(p));
    exact.append(exact_point(p));
  }
  out["vertices"] = doubles;
  out["vertices_exact"] = exact;
  out["faces"] = polyhedron.faces;
  out["location"] = location_dict(region.location);
  return out;
}

py::dict contact_dict(const geometry::Contact& contact) {
  py::dict out;
  out["name"] = contact.name;
  set_point(out, "min", contact.min);
  set_point(out, "max", contact.max);
  out["location"] = location_dict(contact.location);
  return out;
}

const char* shape_name(geometry::Profile_shape shape) {
  switch (shape) {
    case geometry::Profile_shape::constant: return "constant";
    case geometry::Profile_shape::gaussian: return "gaussian";
    case geometry::Profile_shape::erfc: return "erfc";
  }
  return "?";
}

py::dict doping_dict(const geometry::Doping_profile& d) {
  py::dict out;
  out["name"] = d.name;
  out["type"] = d.type == geometry::Dopant_type::donor ? "donor" : "acceptor";
  out["profile"] = shape_name(d.shape);
  set_rational(out, "concentration", d.concentration);
  out["axis"] = d.axis;
  set_rational(out, "position", d.position);
  set_optional(out, "std_dev", d.std_dev);
  set_optional(out, "depth", d.depth);
  set_optional(out, "value", d.value);
  set_optional(out, "length", d.length);
  set_optional_point(out, "window_min", d.window_min);
  set_optional_point(out, "window_max", d.window_max);
  set_rational(out, "lateral_std_dev", d.lateral_std_dev);
  out["regions"] = d.regions;
  out["location"] = location_dict(d.location);
  return out;
}

py::dict refinement_dict(const geometry::Refinement_input& r) {
  py::dict out = limits_dict(r.limits);
  out["max_depth"] = r.max_depth ? py::object(py::int_(*r.max_depth)) : py::object(py::none());
  out["max_points"] = r.max_points ? py::object(py::int_(*r.max_points)) : py::object(py::none());
  set_optional(out, "max_asinh_difference", r.max_asinh_difference);
  set_rational(out, "intrinsic_density", r.intrinsic_density);
  py::list boxes, interfaces, fields;
  for (const geometry::Refinement_box& b : r.boxes) {
    py::dict box = limits_dict(b.limits);
    set_optional_point(box, "min", b.min);
    set_optional_point(box, "max", b.max);
    box["region"] = b.region ? py::object(py::str(*b.region)) : py::object(py::none());
    box["location"] = location_dict(b.location);
    boxes.append(box);
  }
  for (const geometry::Interface_refinement& i : r.interfaces) {
    py::dict interface;
    interface["regions"] = py::make_tuple(i.regions[0], i.regions[1]);
    set_rational(interface, "distance", i.distance);
    set_rational(interface, "max_size", i.max_size);
    interface["location"] = location_dict(i.location);
    interfaces.append(interface);
  }
  for (const geometry::Field_refinement& f : r.fields) {
    py::dict field;
    field["csv_path"] = f.csv_path;
    set_rational(field, "max_difference", f.max_difference);
    field["location"] = location_dict(f.location);
    fields.append(field);
  }
  out["boxes"] = boxes;
  out["interfaces"] = interfaces;
  out["fields"] = fields;
  return out;
}

py::dict read_device(const std::string& path, std::size_t max_grid_lines) {
  geometry::Poly_options poly;
  poly.grid.max_lines_per_axis = max_grid_lines;
  std::optional<pipeline::Pipeline_input> input;
  {
    py::gil_scoped_release unlocked;
    input = pipeline::read_pipeline_input(path, poly);
  }
  py::dict out;
  out["name"] = input->device.name;
  out["file"] = input->file;
  out["sha256"] = pipeline::sha256_hex(input->bytes);
  py::list regions, contacts, doping;
  for (const geometry::Region& region : input->device.regions) regions.append(region_dict(region));
  for (const geometry::Contact& contact : input->device.contacts) contacts.append(contact_dict(contact));
  for (const geometry::Doping_profile& profile : input->refinement.doping) doping.append(doping_dict(profile));
  out["regions"] = regions;
  out["contacts"] = contacts;
  out["refinement"] = refinement_dict(input->refinement.refinement);
  out["doping"] = doping;
  return out;
}

}  // namespace

void bind_device(py::module_& module) {
  module.def("read_device", &read_device, py::arg("path"), py::arg("max_grid_lines"),
             "pipeline::read_pipeline_input: the validated device, its refinement and doping, as plain data");
}

}  // namespace metree::python

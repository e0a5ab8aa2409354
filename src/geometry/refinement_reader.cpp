// The [refinement] and [[doping]] tables of a device file (docs/refinement.md), read exactly like the
// rest of the file (toml_reader.hpp). The device reader has already checked their TOML types.
#include <set>

#include "metree/kernel/lattice.hpp"

#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/refinement_input.hpp"
#include "toml_reader.hpp"

namespace metree::geometry {
namespace {

using detail::type_name;

constexpr std::size_t max_entries = 1000;  // boxes, interfaces, fields, doping profiles each
constexpr int max_refinement_depth = max_supported_depth - 2;  // the lattice keeps two levels for Algorithm 3

const char* axis_name(int k) { return k == 0 ? "x" : k == 1 ? "y" : "z"; }

class Refinement_reader : public detail::Toml_reader {
 public:
  Refinement_reader(std::string_view text, const std::string& file, const Device& device)
      : Toml_reader(text, file), device_(device) {}

  Refinement_and_doping read(const toml::table& root) {
    Refinement_and_doping result;
    if (const auto* r = root.get("refinement"); r != nullptr && r->is_table()) result.refinement = refinement(*r->as_table());
    if (const auto* d = root.get("doping"); d != nullptr && d->is_array_of_tables()) {
      const auto& profiles = *d->as_array();
      if (too_many(profiles, "[[doping]] profiles")) return result;
      for (std::size_t i = 0; i < profiles.size(); ++i)
        if (auto p = doping(*profiles.get(i)->as_table(), i)) result.doping.push_back(std::move(*p));
    }
    return result;
  }

 private:
  bool too_many(const toml::array& a, const std::string& what) {
    if (a.size() <= max_entries) return false;
    error(location(a), "E0111", "too many " + what + ": at most " + std::to_string(max_entries) + " are supported, not " +
                                    std::to_string(a.size()));
    return true;
  }

  std::optional<Rational> positive(const toml::node& node, const std::string& what, bool allow_zero = false) {
    auto x = number(node, what);
    if (x && (sgn(*x) < 0 || (!allow_zero && sgn(*x) == 0))) {
      error(location(node), "E0801", what + " must be " + (allow_zero ? "non-negative" : "positive") + ", not " +
                                         to_exact_string(*x));
      return std::nullopt;
    }
    return x;
  }

  // A length per axis: one number for all three axes, or [hx, hy, hz].
  std::optional<Axis_lengths> lengths(const toml::node& node, const std::string& what) {
    Axis_lengths result;
    if (const auto* a = node.as_array()) {
      if (a->size() != 3) {
        error(location(node), "E0108", what + " must have 3 elements, not " + std::to_string(a->size()));
        return std::nullopt;
      }
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        result[static_cast<std::size_t>(k)] = positive(*a->get(static_cast<std::size_t>(k)), what + " along " + axis_name(k));
        ok = ok && result[static_cast<std::size_t>(k)].has_value();
      }
      if (!ok) return std::nullopt;
      return result;
    }
    auto x = positive(node, what);
    if (!x) return std::nullopt;
    result.fill(*x);
    return result;
  }

  Size_limits limits(const std::vector<const toml::node*>& k, std::size_t max_key, std::size_t min_key,
                     const std::string& context, const toml::node& where) {
    Size_limits l;
    if (k[max_key]) l.max_size = lengths(*k[max_key], context + " max_size").value_or(Axis_lengths{});
    if (k[min_key]) l.min_size = lengths(*k[min_key], context + " min_size").value_or(Axis_lengths{});
    for (std::size_t a = 0; a < 3; ++a)
      if (l.max_size[a] && l.min_size[a] && *l.min_size[a] > *l.max_size[a])
        error(location(where), "E0802", context + ": min_size " + to_exact_string(*l.min_size[a]) + " exceeds max_size " +
                                            to_exact_string(*l.max_size[a]) + " along " + axis_name(static_cast<int>(a)));
    return l;
  }

  std::optional<std::int64_t> integer(const toml::node& node, const std::string& what, std::int64_t lo, std::int64_t hi) {
    const auto* i = node.as_integer();
    if (i == nullptr) {
      error(location(node), "E0104", what + " must be an integer, not " + type_name(node.type()));
      return std::nullopt;
    }
    if (i->get() < lo || i->get() > hi) {
      error(location(node), "E0805", what + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                                         ", not " + std::to_string(i->get()));
      return std::nullopt;
    }
    return i->get();
  }

  bool known_region(const toml::node& node, const std::string& name, const std::string& context) {
    for (const auto& r : device_.regions)
      if (r.name == name) return true;
    error(location(node), "E0804", context + " names an unknown region '" + name + "'");
    return false;
  }

  // A box { min, max } with min < max on every axis.
  std::optional<std::pair<Rational_point, Rational_point>> box(const toml::node& node, const std::string& context) {
    const auto* t = table(node, context);
    if (t == nullptr) return std::nullopt;
    const auto k = keys(*t, {"min", "max"}, context);
    std::optional<Rational_point> lo, hi;
    if (k[0]) lo = point<3>(*k[0], context + " min"); else missing(node, "min", context);
    if (k[1]) hi = point<3>(*k[1], context + " max"); else missing(node, "max", context);
    if (!lo || !hi) return std::nullopt;
    for (int a = 0; a < 3; ++a)
      if ((*lo)[static_cast<std::size_t>(a)] >= (*hi)[static_cast<std::size_t>(a)]) {
        error(location(node), "E0803", context + " has min >= max along " + axis_name(a));
        return std::nullopt;
      }
    return std::pair{*lo, *hi};
  }

  Refinement_input refinement(const toml::table& t) {
    Refinement_input r;
    const auto k = keys(t, {"max_size", "min_size", "max_depth", "max_points", "max_asinh_difference", "intrinsic_density",
                            "box", "interface", "field"},
                        "[refinement]");
    r.limits = limits(k, 0, 1, "[refinement]", t);
    if (k[2]) r.max_depth = static_cast<int>(integer(*k[2], "[refinement] max_depth", 0, max_refinement_depth).value_or(default_max_depth));
    if (k[3]) r.max_points = static_cast<std::uint64_t>(integer(*k[3], "[refinement] max_points", 1, 4'000'000'000).value_or(1));
    if (k[4]) r.max_asinh_difference = positive(*k[4], "[refinement] max_asinh_difference");
    if (k[5]) r.intrinsic_density = positive(*k[5], "[refinement] intrinsic_density").value_or(r.intrinsic_density);
    for (std::size_t i = 6; i < 9; ++i) {
      if (!k[i]) continue;
      const auto* a = k[i]->as_array();
      const std::string name = i == 6 ? "box" : i == 7 ? "interface" : "field";
      if (a == nullptr || !a->is_array_of_tables()) {
        error(location(*k[i]), "E0104", "'refinement." + name + "' must be an array of tables ([[refinement." + name + "]])");
        continue;
      }
      if (too_many(*a, "[[refinement." + name + "]] tables")) continue;
      for (std::size_t j = 0; j < a->size(); ++j) {
        const auto& entry = *a->get(j)->as_table();
        const std::string context = "[[refinement." + name + "]] " + std::to_string(j);
        if (i == 6) {
          if (auto b = refinement_box(entry, context)) r.boxes.push_back(std::move(*b));
        } else if (i == 7) {
          if (auto f = interface(entry, context)) r.interfaces.push_back(std::move(*f));
        } else {
          if (auto f = field(entry, context)) r.fields.push_back(std::move(*f));
        }
      }
    }
    return r;
  }

  std::optional<Refinement_box> refinement_box(const toml::table& t, const std::string& context) {
    Refinement_box b;
    b.location = location(t);
    const auto k = keys(t, {"min", "max", "region", "max_size", "min_size"}, context);
    bool ok = true;
    if (k[0] || k[1]) {
      std::optional<Rational_point> lo, hi;
      if (k[0]) lo = point<3>(*k[0], context + " min"); else missing(t, "min", context);
      if (k[1]) hi = point<3>(*k[1], context + " max"); else missing(t, "max", context);
      ok = lo && hi;
      for (int a = 0; ok && a < 3; ++a)
        if ((*lo)[static_cast<std::size_t>(a)] >= (*hi)[static_cast<std::size_t>(a)]) {
          error(b.location, "E0803", context + " has min >= max along " + axis_name(a));
          ok = false;
        }
      if (ok) b.min = lo, b.max = hi;
    }
    if (k[2]) {
      if (auto s = string(*k[2], context + " region"); s && known_region(*k[2], *s, context)) b.region = *s; else ok = false;
    }
    if (!k[0] && !k[1] && !k[2]) {
      error(b.location, "E0103", context + " needs a box (min and max), a region, or both");
      ok = false;
    }
    if (!k[3] && !k[4]) {
      error(b.location, "E0103", context + " sets neither max_size nor min_size");
      ok = false;
    }
    b.limits = limits(k, 3, 4, context, t);
    if (!ok) return std::nullopt;
    return b;
  }

  std::optional<Interface_refinement> interface(const toml::table& t, const std::string& context) {
    Interface_refinement f;
    f.location = location(t);
    const auto k = keys(t, {"regions", "distance", "max_size"}, context);
    bool ok = true;
    if (k[0]) {
      const auto* a = array(*k[0], context + " regions", 2);
      ok = a != nullptr;
      for (std::size_t i = 0; ok && i < 2; ++i) {
        auto s = string(*a->get(i), context + " regions " + std::to_string(i));
        ok = s && known_region(*a->get(i), *s, context);
        if (ok) f.regions[i] = *s;
      }
      if (ok && f.regions[0] == f.regions[1]) {
        error(location(*k[0]), "E0806", context + " names region '" + f.regions[0] + "' twice: an interface lies between two regions");
        ok = false;
      }
    } else {
      missing(t, "regions", context);
      ok = false;
    }
    std::optional<Rational> distance, size;
    if (k[1]) distance = positive(*k[1], context + " distance", true); else missing(t, "distance", context);
    if (k[2]) size = positive(*k[2], context + " max_size"); else missing(t, "max_size", context);
    if (!ok || !distance || !size) return std::nullopt;
    f.distance = *distance;
    f.max_size = *size;
    return f;
  }

  std::optional<Field_refinement> field(const toml::table& t, const std::string& context) {
    Field_refinement f;
    f.location = location(t);
    const auto k = keys(t, {"file", "max_difference"}, context);
    std::optional<std::string> path;
    std::optional<Rational> difference;
    if (k[0]) path = string(*k[0], context + " file"); else missing(t, "file", context);
    if (k[1]) difference = positive(*k[1], context + " max_difference"); else missing(t, "max_difference", context);
    if (!path || !difference) return std::nullopt;
    if (path->empty()) {
      error(location(*k[0]), "E0807", context + " file is empty");
      return std::nullopt;
    }
    f.csv_path = *path;
    f.max_difference = *difference;
    return f;
  }

  // A [[doping]] table being read: the table, the node of each known key (in the order of doping()'s key
  // list, null when absent) and the profile's name in messages.
  struct Doping_table {
    const toml::table& table;
    const std::vector<const toml::node*>& nodes;
    const std::string& context;
  };

  std::optional<Doping_profile> doping(const toml::table& t, std::size_t index) {
    Doping_profile p;
    p.location = location(t);
    std::string context = "[[doping]] " + std::to_string(index);
    if (const auto* n = t.get("name"); n != nullptr && n->is_string()) context = "[[doping]] '" + n->as_string()->get() + "'";
    const auto k = keys(t, {"name", "type", "profile", "concentration", "axis", "position", "std_dev", "depth", "value",
                            "length", "window", "lateral_std_dev", "regions"},
                        context);
    const Doping_table d{t, k, context};
    // Both steps run, so that one profile's problems are all reported.
    const bool kind_ok = doping_kind(d, p);
    const bool extent_ok = doping_extent(d, p);
    bool ok = kind_ok && extent_ok;
    if (ok) ok = shape_parameters_fit(p, k, context);
    if (!ok) return std::nullopt;
    return p;
  }

  // The index in `options` of the string at key `key`, or -1 after reporting it missing or none of them.
  int choice(const Doping_table& d, std::size_t key, std::initializer_list<std::string_view> options, const std::string& what) {
    if (!d.nodes[key]) {
      missing(d.table, what, d.context);
      return -1;
    }
    const auto s = string(*d.nodes[key], d.context + " " + what);
    if (!s) return -1;
    int i = 0;
    std::string list;
    for (auto o : options) {
      if (*s == o) return i;
      list += (i++ ? ", " : "") + std::string("\"") + std::string(o) + "\"";
    }
    error(location(*d.nodes[key]), "E0901", d.context + " " + what + " must be one of " + list + ", not \"" + *s + "\"");
    return -1;
  }

  // Reads the profile's name, dopant type, shape and peak concentration; returns whether all are valid.
  bool doping_kind(const Doping_table& d, Doping_profile& p) {
    const auto& k = d.nodes;
    bool ok = true;
    if (k[0]) {
      if (auto s = string(*k[0], d.context + " name")) p.name = *s; else ok = false;
    }
    const int type = choice(d, 1, {"donor", "acceptor"}, "type");
    const int shape = choice(d, 2, {"constant", "gaussian", "erfc"}, "profile");
    ok = ok && type >= 0 && shape >= 0;
    if (type >= 0) p.type = static_cast<Dopant_type>(type);
    if (shape >= 0) p.shape = static_cast<Profile_shape>(shape);
    if (k[3]) {
      auto c = positive(*k[3], d.context + " concentration");
      if (c) p.concentration = *c; else ok = false;
    } else {
      missing(d.table, "concentration", d.context);
      ok = false;
    }
    return ok;
  }

  // Reads where the profile lies and how it falls off: axis, position, the shape's lengths, window,
  // lateral spread and regions; returns whether all are valid.
  bool doping_extent(const Doping_table& d, Doping_profile& p) {
    const auto& k = d.nodes;
    const std::string& context = d.context;
    bool ok = true;
    if (k[4]) {
      const auto s = string(*k[4], context + " axis");
      if (s && (*s == "x" || *s == "y" || *s == "z")) {
        p.axis = *s == "x" ? 0 : *s == "y" ? 1 : 2;
      } else {
        if (s) error(location(*k[4]), "E0901", context + " axis must be \"x\", \"y\" or \"z\", not \"" + *s + "\"");
        ok = false;
      }
    }
    if (k[5]) {
      if (auto x = number(*k[5], context + " position")) p.position = *x; else ok = false;
    }
    auto read_positive = [&](std::size_t key, std::optional<Rational>& out, const std::string& what) {
      if (!k[key]) return;
      out = positive(*k[key], context + " " + what);
      if (!out) ok = false;
    };
    read_positive(6, p.std_dev, "std_dev");
    read_positive(7, p.depth, "depth");
    read_positive(8, p.value, "value");
    read_positive(9, p.length, "length");
    if (k[10]) {
      if (auto b = box(*k[10], context + " window")) p.window_min = b->first, p.window_max = b->second; else ok = false;
    }
    if (k[11]) {
      if (auto s = positive(*k[11], context + " lateral_std_dev", true)) p.lateral_std_dev = *s; else ok = false;
    }
    if (k[12]) {
      if (const auto* a = array(*k[12], context + " regions")) {
        for (std::size_t i = 0; i < a->size(); ++i) {
          auto s = string(*a->get(i), context + " regions " + std::to_string(i));
          if (s && known_region(*a->get(i), *s, context)) p.regions.push_back(*s); else ok = false;
        }
      } else {
        ok = false;
      }
    }
    return ok;
  }

  // Each profile shape takes exactly its own parameters.
  bool shape_parameters_fit(const Doping_profile& p, const std::vector<const toml::node*>& k, const std::string& context) {
    const bool has_std_dev = k[6] != nullptr, has_depth = k[7] != nullptr, has_value = k[8] != nullptr, has_length = k[9] != nullptr;
    auto refuse = [&](const std::string& why) {
      error(p.location, "E0903", context + ": " + why);
      return false;
    };
    switch (p.shape) {
      case Profile_shape::constant:
        if (has_std_dev || has_depth || has_value || has_length)
          return refuse("a constant profile takes none of std_dev, depth, value and length");
        return true;
      case Profile_shape::gaussian:
        if (has_length) return refuse("a gaussian profile takes std_dev (or depth and value), not length");
        if (has_std_dev == (has_depth || has_value)) return refuse("a gaussian profile needs std_dev, or depth and value, not both");
        if (!has_std_dev && !(has_depth && has_value)) return refuse("a gaussian profile given by depth also needs value, and the other way round");
        if (has_value && *p.value >= p.concentration) {
          error(location(*k[8]), "E0904", context + " value " + to_exact_string(*p.value) +
                                              " must be below the peak concentration " + to_exact_string(p.concentration));
          return false;
        }
        return true;
      case Profile_shape::erfc:
        if (has_std_dev || has_depth || has_value) return refuse("an erfc profile takes length only");
        if (!has_length) return refuse("an erfc profile needs length");
        return true;
    }
    return true;
  }

  const Device& device_;
};

}  // namespace

Refinement_and_doping read_refinement_toml(std::string_view text, const std::string& file_name, const Device& device) {
  Refinement_reader reader(text, file_name, device);
  const toml::table root = detail::parse_toml(text, file_name);
  Refinement_and_doping result = reader.read(root);
  if (!reader.diagnostics().empty()) detail::throw_sorted(std::move(reader.diagnostics()));
  return result;
}

Refinement_and_doping read_refinement(std::string_view text, const std::string& file_name, const Device& device) {
  if (!file_name.ends_with(".toml")) return {};
  return read_refinement_toml(text, file_name, device);
}

Refinement_and_doping read_refinement_file(const std::string& path, const Device& device) {
  if (!path.ends_with(".toml")) return {};
  return read_refinement_toml(read_text_file(path), path, device);
}

}  // namespace metree::geometry

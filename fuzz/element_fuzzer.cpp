// Fuzz harness for the element algebra: regular refinement of macro-elements (Section 3.3).
//
// The input decodes (fuzz/decode.h) to a macro-element and a sequence of splits. Each split asks for a
// random axis set; when that set is not closed the harness checks the refusal and splits across the
// smallest closed superset instead, then follows one child to the next split. After every split the
// children must tile the parent exactly (the oracles below); a failed oracle aborts with a message.
// Running out of lattice resolution (Limit_error, an odd extent) is an accepted end of the sequence.
//
// Input layout (fuzz/README.md):
//   byte 0          selector: 0, 1, 2 = brick, prism, pyramid (split sequence); 3 = raw element (validate)
//   split sequence  orientation (1 byte), per axis x, y, z: min (3 bytes), extent mantissa (2), extent
//                   exponent (1), symmetry index (1); then per split: axis set (1 byte, 0..7; 0 tests
//                   the refusal of an empty set and reads nothing more), an unused byte (1),
//                   child to follow (1)
//   raw element     type (1 byte, 0..3), orientation (1), per axis: min (1), max (1)
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "decode.h"
#include "metree/testing/split_oracles.hpp"
#include "metree/element.hpp"
#include "metree/kernel.hpp"
#include "metree/kernel/vector.hpp"

using namespace metree::element;

namespace {

using metree::element::Axis_set;
using metree::element::Children;
using metree::Convex_polytope;
using metree::element::Cube_symmetry;
using metree::element::Element;
using metree::element::Element_type;
using metree::Lattice_point;
using metree::Rational;
using metree::Rational_point;
using metree::fuzz::fail;

constexpr int max_splits = 5;
constexpr std::size_t max_input_size = 256;

// ---- Descriptions for failure messages -----------------------------------------------------------

std::string describe(const std::vector<Rational_point>& points) {
  std::string s = "{";
  for (const auto& p : points) s += (s.size() > 1 ? ", " : "") + metree::to_exact_string(p);
  return s + "}";
}

std::string describe(const Element& e) { return metree::element::to_string(e); }

std::string describe_split(const Element& parent, Axis_set axes, const Children& children) {
  std::string s = "parent: " + describe(parent) + "\naxes:   " + axes.to_string() + "\nchildren:";
  for (std::size_t k = 0; k < children.size(); ++k) s += "\n  [" + std::to_string(k) + "] " + describe(children[k]);
  return s;
}

// ---- Independent descriptions of the geometry ------------------------------------------------------

// The axes along which the vertex set is symmetric under the reflection through the box centre,
// computed from vertices() alone: all three for a brick, the extrusion axis of a prism, none for a
// pyramid.
Axis_set product_axes(const Element& e) {
  auto v = metree::element::vertices(e);
  std::sort(v.begin(), v.end());
  unsigned bits = 0;
  for (int axis = 0; axis < 3; ++axis) {
    auto reflected = v;
    for (auto& p : reflected) p[axis] = e.box.min[axis] + e.box.max[axis] - p[axis];
    std::sort(reflected.begin(), reflected.end());
    if (reflected == v) bits |= 1u << axis;
  }
  return Axis_set(bits);
}

// The closed axis sets of Section 3.3, from the shape alone: a brick splits across any axes, a prism
// across its extrusion axis, across the two axes of its triangles, or across all three, a pyramid only
// across all three.
bool is_closed_by_paper(const Element& e, Axis_set axes) {
  switch (e.type) {
    case Element_type::brick: return !axes.is_empty();
    case Element_type::prism: {
      const Axis_set extrusion = product_axes(e);
      return axes == extrusion || axes == Axis_set(7u & ~extrusion.bits()) || axes == Axis_set::all();
    }
    case Element_type::pyramid: return axes == Axis_set::all();
  }
  return false;
}

Axis_set smallest_closed_superset_by_paper(const Element& e, Axis_set axes) {
  std::optional<Axis_set> smallest;
  for (unsigned bits = 1; bits < 8; ++bits) {
    const Axis_set candidate(bits);
    if (candidate.includes(axes) && is_closed_by_paper(e, candidate) && (!smallest || smallest->includes(candidate)))
      smallest = candidate;
  }
  // The closed supersets form a chain for every type, so the loop found the least one.
  return *smallest;
}

// Children per type (brick, prism, pyramid) by Section 3.3 for a closed split across `axes`.
std::array<int, 3> child_counts_by_paper(Element_type type, Axis_set axes) {
  switch (type) {
    case Element_type::brick: return {1 << axes.size(), 0, 0};
    case Element_type::prism:
      return axes.size() == 1 ? std::array<int, 3>{0, 2, 0}
                              : axes.size() == 2 ? std::array<int, 3>{1, 2, 0} : std::array<int, 3>{2, 4, 0};
    case Element_type::pyramid: return {1, 2, 2};
  }
  return {0, 0, 0};
}

bool has_odd_extent(const Element& e, Axis_set axes) {
  for (int axis = 0; axis < 3; ++axis)
    if (axes.contains(axis) && e.box.extent(axis) % 2 != 0) return true;
  return false;
}

// ---- Oracles ------------------------------------------------------------------------------------

void check_shape(const Element& e, const std::string& context) {
  try {
    metree::element::validate(e);
  } catch (const metree::Input_error& error) {
    fail("every element is valid", context + "\n" + describe(e) + ": " + error.what());
  }
  const Axis_set product = product_axes(e);
  const bool ok = e.type == Element_type::brick   ? product == Axis_set::all()
                  : e.type == Element_type::prism ? product.size() == 1
                                                  : product.is_empty();
  METREE_FUZZ_CHECK(ok, "the vertices form the element's type",
                    context + "\n" + describe(e) + " has reflection axes " + product.to_string());
  const auto expected = metree::testing::sorted_rational_vertices(e);
  const auto polytope_vertices = metree::element::polytope(e).vertices();
  METREE_FUZZ_CHECK(polytope_vertices == expected, "polytope(e).vertices() are the vertices of e",
                    context + "\n" + describe(e) + "\nvertices(e):          " + describe(expected) +
                        "\npolytope(e).vertices: " + describe(polytope_vertices));
  const Rational exact = metree::element::volume(e), measured = metree::element::polytope(e).volume();
  METREE_FUZZ_CHECK(exact == measured, "volume(e) is the volume of polytope(e)",
                    context + "\n" + describe(e) + "\nvolume(e) = " + metree::to_exact_string(exact) +
                        ", polytope(e).volume() = " + metree::to_exact_string(measured));
}

void check_closure(const Element& e, Axis_set axes) {
  const bool closed = metree::element::is_closed_split(e, axes);
  METREE_FUZZ_CHECK(closed == is_closed_by_paper(e, axes), "is_closed_split follows Section 3.3",
                    describe(e) + " across " + axes.to_string() + ": is_closed_split says " +
                        (closed ? "closed" : "not closed"));
  const Axis_set superset = metree::element::smallest_closed_superset(e, axes);
  const Axis_set expected = smallest_closed_superset_by_paper(e, axes);
  METREE_FUZZ_CHECK(superset == expected, "smallest_closed_superset is the least closed superset",
                    describe(e) + " across " + axes.to_string() + ": smallest_closed_superset says " +
                        superset.to_string() + ", Section 3.3 gives " + expected.to_string());
}

void check_children(const Element& parent, Axis_set axes, const Children& children) {
  const std::string context = describe_split(parent, axes, children);

  std::array<int, 3> counts{0, 0, 0};
  for (const auto& child : children) ++counts[static_cast<std::size_t>(child.type)];
  const auto expected_counts = child_counts_by_paper(parent.type, axes);
  METREE_FUZZ_CHECK(counts == expected_counts, "the children's types follow Section 3.3",
                    context + "\nexpected " + std::to_string(expected_counts[0]) + " bricks, " +
                        std::to_string(expected_counts[1]) + " prisms, " + std::to_string(expected_counts[2]) +
                        " pyramids");

  for (const auto& child : children) check_shape(child, context);

  // Tiling and closure (testing/split_oracles.hpp): volumes add up, children inside the parent with
  // disjoint interiors, each the parent clipped to its sub-box, with admissible vertices only.
  const std::span<const Element> pieces(children.data(), children.size());
  const std::string tiling = metree::testing::check_tiling(parent, pieces);
  METREE_FUZZ_CHECK(tiling.empty(), "the children tile the parent", context + "\n" + tiling);
  const std::string closure = metree::testing::check_closure(parent, axes, pieces);
  METREE_FUZZ_CHECK(closure.empty(), "the children are the parent's pieces in its sub-boxes", context + "\n" + closure);
}

// The split commutes with the cube symmetries acting on the lattice: transforming the element and the
// axes, then splitting, gives the transformed children.
void check_transformed(const Element& e, Cube_symmetry s, Axis_set axes, const Children* children) {
  const Element image = metree::element::transformed(e, s);
  const std::string context = describe(e) + " under symmetry " + std::to_string(s.index()) + " " + s.to_string() +
                              " is " + describe(image);
  METREE_FUZZ_CHECK(image.type == e.type, "transformed keeps the type", context);
  check_shape(image, context);
  METREE_FUZZ_CHECK(metree::element::volume(image) == metree::element::volume(e), "transformed keeps the volume", context);
  std::vector<Lattice_point> expected;
  for (const auto& p : metree::element::vertices(e)) expected.push_back(s.apply_to_lattice(p));
  auto actual = metree::element::vertices(image);
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  METREE_FUZZ_CHECK(actual == expected, "transformed maps the vertices by the symmetry", context);

  for (unsigned bits = 1; bits < 8; ++bits) {
    const Axis_set a(bits);
    METREE_FUZZ_CHECK(metree::element::is_closed_split(image, s.push_axes(a)) == metree::element::is_closed_split(e, a),
                      "is_closed_split commutes with the symmetries", context + "\naxes " + a.to_string());
    METREE_FUZZ_CHECK(metree::element::smallest_closed_superset(image, s.push_axes(a)) ==
                          s.push_axes(metree::element::smallest_closed_superset(e, a)),
                      "smallest_closed_superset commutes with the symmetries", context + "\naxes " + a.to_string());
  }

  std::optional<Children> image_children;
  try {
    image_children = metree::element::split(image, s.push_axes(axes));
  } catch (const metree::Limit_error& error) {
    METREE_FUZZ_CHECK(children == nullptr, "split of the image reaches the depth limit iff split of the element does",
                      context + "\naxes " + axes.to_string() + ": " + error.what());
    return;
  }
  METREE_FUZZ_CHECK(children != nullptr, "split of the image reaches the depth limit iff split of the element does",
                    context + "\naxes " + axes.to_string() + ": the image split, the element did not");
  std::vector<Element> expected_children, actual_children(image_children->begin(), image_children->end());
  for (const auto& child : *children) expected_children.push_back(metree::element::transformed(child, s));
  std::sort(expected_children.begin(), expected_children.end());
  std::sort(actual_children.begin(), actual_children.end());
  METREE_FUZZ_CHECK(actual_children == expected_children, "split commutes with the symmetries",
                    context + "\n" + describe_split(e, axes, *children) + "\n" +
                        describe_split(image, s.push_axes(axes), *image_children));
}

void check_empty_split_refused(const Element& e) {
  try {
    (void)metree::element::split(e, Axis_set());
  } catch (const metree::element::Unclosed_split_error&) {
    fail("split across no axes throws std::invalid_argument", describe(e) + ": threw Unclosed_split_error");
  } catch (const std::invalid_argument&) {
    return;
  }
  fail("split across no axes throws std::invalid_argument", describe(e) + ": returned children");
}

// One split of `e` across `requested`; the children, or none at the depth limit.
std::optional<Children> split_checked(const Element& e, Axis_set requested, Cube_symmetry s) {
  check_closure(e, requested);
  const bool closed = metree::element::is_closed_split(e, requested);
  const Axis_set superset = metree::element::smallest_closed_superset(e, requested);
  Axis_set axes = requested;
  std::optional<Children> children;
  try {
    children = metree::element::split(e, requested);
    METREE_FUZZ_CHECK(closed, "split throws Unclosed_split_error iff is_closed_split is false",
                      describe(e) + " across " + requested.to_string() + " split although not closed");
  } catch (const metree::element::Unclosed_split_error& error) {
    METREE_FUZZ_CHECK(!closed, "split throws Unclosed_split_error iff is_closed_split is false",
                      describe(e) + " across " + requested.to_string() + ": " + error.what());
    METREE_FUZZ_CHECK(error.suggestion() == superset, "Unclosed_split_error suggests smallest_closed_superset",
                      describe(e) + " across " + requested.to_string() + ": suggestion " +
                          error.suggestion().to_string() + ", smallest_closed_superset " + superset.to_string());
    axes = superset;
  } catch (const metree::Limit_error&) {
    // Checked below, on the closed set.
  }
  if (!children) {
    try {
      children = metree::element::split(e, axes);
    } catch (const metree::Limit_error& error) {
      METREE_FUZZ_CHECK(has_odd_extent(e, axes), "split reaches the depth limit iff a split extent is odd",
                        describe(e) + " across " + axes.to_string() + ": " + error.what());
      check_transformed(e, s, axes, nullptr);
      return std::nullopt;
    }
  }
  METREE_FUZZ_CHECK(!has_odd_extent(e, axes), "split reaches the depth limit iff a split extent is odd",
                    describe(e) + " across " + axes.to_string() + " split an odd extent");
  check_children(e, axes, *children);
  check_transformed(e, s, axes, &*children);
  return children;
}

// Raw elements: validate accepts exactly the valid ones, and every function that validates refuses
// the others with Input_error.
void check_raw_element(const Element& e) {
  constexpr std::array<int, 4> orientation_counts{1, 12, 24, 0};  // Section 3.2: 1, 12, 24; type 3 is none
  bool valid = e.orientation < orientation_counts[std::min<std::size_t>(static_cast<std::size_t>(e.type), 3)];
  for (int axis = 0; axis < 3; ++axis) valid = valid && e.box.min[axis] < e.box.max[axis];
  const std::string context = describe(e) + " (type " + std::to_string(static_cast<int>(e.type)) + ")";
  auto refuses = [&](const char* name, auto&& call) {
    try {
      call();
    } catch (const metree::Input_error&) {
      return;
    }
    fail("functions that validate refuse an invalid element with Input_error", context + ": " + name + " accepted it");
  };
  if (valid) {
    try {
      metree::element::validate(e);
    } catch (const metree::Input_error& error) {
      fail("validate accepts every valid element", context + ": " + error.what());
    }
    check_shape(e, "raw element");
    return;
  }
  refuses("validate", [&] { metree::element::validate(e); });
  refuses("polytope", [&] { (void)metree::element::polytope(e); });
  refuses("volume", [&] { (void)metree::element::volume(e); });
  refuses("side_of", [&] { (void)metree::element::side_of(e, Rational_point{0, 0, 0}); });
  refuses("split", [&] { (void)metree::element::split(e, Axis_set::all()); });
  refuses("transformed", [&] { (void)metree::element::transformed(e, Cube_symmetry()); });
  refuses("is_closed_split", [&] { (void)metree::element::is_closed_split(e, Axis_set::all()); });
  refuses("smallest_closed_superset", [&] { (void)metree::element::smallest_closed_superset(e, Axis_set::of(0)); });
}

int run(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > max_input_size) return -1;
  metree::fuzz::Byte_decoder in(data, size);
  const int selector = in.consume_integral_in_range<int>(0, 3);
  if (selector == 3) {
    check_raw_element(metree::fuzz::decode_raw_element(in));
    return 0;
  }
  Element current = metree::fuzz::decode_element(in, static_cast<Element_type>(selector));
  const Cube_symmetry symmetry = metree::fuzz::decode_symmetry(in);
  check_shape(current, "root element");
  int splits = 0;
  for (int step = 0; step < 2 * max_splits && splits < max_splits && !in.is_exhausted(); ++step) {
    const Axis_set requested = metree::fuzz::decode_axis_set(in, /*allow_empty=*/true);
    if (requested.is_empty()) {
      check_empty_split_refused(current);
      continue;
    }
    // Once the pair of children whose overlap was tested exactly; now every pair whose boxes overlap is.
    // The byte stays, so that the corpus decodes as before.
    (void)in.consume_byte();
    const auto children = split_checked(current, requested, symmetry);
    ++splits;
    if (!children) break;  // the depth limit: an accepted end
    current = (*children)[in.consume_integral_in_range<std::size_t>(0, children->size() - 1)];
  }
  return splits == 0 ? -1 : 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return metree::fuzz::run_guarded(run, data, size);
}

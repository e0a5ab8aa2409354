// Properties of regular refinement (Section 3.3): children tile the parent, are macro-elements again
// (closure, Theorem 5 (ii)), and splitting commutes with the cube symmetries, lattice translations and
// scaling each axis by a positive rational. Claim ids refer to docs/element.md.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "metree/element.hpp"
#include "metree/kernel.hpp"
#include "metree/testing/generators.hpp"
#include "metree/testing/split_oracles.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace metree {
namespace {

std::vector<Element> as_vector(const Children& c) { return {c.begin(), c.end()}; }
std::vector<Element> sorted(std::vector<Element> v) {
  std::sort(v.begin(), v.end());
  return v;
}

void tag(const Element& e) { RC_TAG(std::string(to_string(e.type)) + " " + std::to_string(e.orientation)); }

// ELEM-TILE: the children of a closed split tile the parent.
RC_GTEST_PROP(Split, ChildrenTileTheParent, (const Element& parent)) {
  tag(parent);
  const Axis_set axes = smallest_closed_superset(parent, *testing::nonempty_axis_set());
  const auto failure = testing::check_tiling(parent, as_vector(split(parent, axes)));
  RC_ASSERT(failure == "");
}

// ELEM-CLOSE: the children are macro-elements, each the parent's piece in one sub-box, with vertices
// at parent vertices, edge midpoints, quadrilateral face centres or the box centre.
RC_GTEST_PROP(Split, ChildrenAreMacroElements, (const Element& parent)) {
  RC_CLASSIFY(parent.type == Element_type::brick, "brick");
  RC_CLASSIFY(parent.type == Element_type::prism, "prism");
  RC_CLASSIFY(parent.type == Element_type::pyramid, "pyramid");
  const Axis_set axes = smallest_closed_superset(parent, *testing::nonempty_axis_set());
  const auto failure = testing::check_closure(parent, axes, as_vector(split(parent, axes)));
  RC_ASSERT(failure == "");
}

// ELEM-REFUSE: split refuses exactly the unclosed sets, and the suggested superset is the smallest
// closed one (found here by brute force over all seven sets).
RC_GTEST_PROP(Split, RefusesExactlyTheUnclosedSets, (const Element& parent)) {
  const Axis_set axes = *testing::nonempty_axis_set();
  Axis_set smallest;
  int smallest_size = 4;
  for (unsigned bits = 1; bits < 8; ++bits)
    if (Axis_set(bits).includes(axes) && is_closed_split(parent, Axis_set(bits)) && Axis_set(bits).size() < smallest_size)
      smallest = Axis_set(bits), smallest_size = Axis_set(bits).size();
  RC_ASSERT(smallest_closed_superset(parent, axes) == smallest);
  if (is_closed_split(parent, axes)) {
    RC_ASSERT(smallest == axes);
    RC_ASSERT(!split(parent, axes).empty());
  } else {
    try {
      split(parent, axes);
      RC_FAIL("an unclosed split was accepted");
    } catch (const Unclosed_split_error& e) {
      RC_ASSERT(e.suggestion() == smallest);
    }
  }
}

// ELEM-DEEP: random refinement sequences of random depth stay closed and keep tiling the root.
RC_GTEST_PROP(Split, RandomRefinementSequencesStayClosed, ()) {
  const Element root = *testing::element(8);
  tag(root);
  const int steps = *rc::gen::inRange(1, 8);
  std::vector<Element> leaves{root};
  for (int step = 0; step < steps; ++step) {
    const std::size_t pick = *rc::gen::inRange<std::size_t>(0, leaves.size());
    const Element parent = leaves[pick];
    const Axis_set axes = smallest_closed_superset(parent, *testing::nonempty_axis_set());
    const auto children = as_vector(split(parent, axes));
    const auto failure = testing::check_split(parent, axes, children);
    RC_ASSERT(failure == "");
    leaves.erase(leaves.begin() + static_cast<std::ptrdiff_t>(pick));
    leaves.insert(leaves.end(), children.begin(), children.end());
  }
  Rational sum = 0;
  for (const auto& leaf : leaves) sum += volume(leaf);
  RC_ASSERT(sum == volume(root));
  RC_ASSERT(testing::check_tiling(root, leaves) == "");
}

// ELEM-SYM: splitting commutes with the 48 cube symmetries acting on the lattice.
RC_GTEST_PROP(Split, CommutesWithCubeSymmetries, (const Element& parent)) {
  const Cube_symmetry s = *testing::cube_symmetry();
  const Axis_set axes = *testing::nonempty_axis_set();
  const Element image = transformed(parent, s);
  RC_ASSERT(is_closed_split(image, s.push_axes(axes)) == is_closed_split(parent, axes));
  RC_ASSERT(smallest_closed_superset(image, s.push_axes(axes)) == s.push_axes(smallest_closed_superset(parent, axes)));
  const Axis_set closed = smallest_closed_superset(parent, axes);
  std::vector<Element> mapped;
  for (const auto& c : split(parent, closed)) mapped.push_back(transformed(c, s));
  RC_ASSERT(sorted(as_vector(split(image, s.push_axes(closed)))) == sorted(mapped));
}

// ELEM-TRANS: splitting commutes with lattice translations.
RC_GTEST_PROP(Split, CommutesWithTranslations, (const Element& parent)) {
  const auto offset = rc::gen::inRange<Lattice_coordinate>(-(Lattice_coordinate{1} << 40), Lattice_coordinate{1} << 40);
  const Lattice_point t{{*offset, *offset, *offset}};
  auto shift = [&](Element e) {
    for (int axis = 0; axis < 3; ++axis) e.box.min[axis] += t[axis], e.box.max[axis] += t[axis];
    return e;
  };
  const Axis_set axes = smallest_closed_superset(parent, *testing::nonempty_axis_set());
  std::vector<Element> shifted;
  for (const auto& c : split(parent, axes)) shifted.push_back(shift(c));
  RC_ASSERT(as_vector(split(shift(parent), axes)) == shifted);
}

// ELEM-SCALE: splitting commutes with x -> s x + b per axis (s > 0 rational): the physical image of
// every child is the piece of the physical parent in the sub-box cut at the physical midplanes.
RC_GTEST_PROP(Split, CommutesWithRationalScaling, (const Element& parent)) {
  std::array<Rational, 3> scale, shift;
  for (std::size_t k = 0; k < 3; ++k) {
    scale[k] = *testing::positive_rational();
    shift[k] = *testing::rational();
  }
  auto map_point = [&](const Rational_point& p) {
    Rational_point q;
    for (std::size_t k = 0; k < 3; ++k) q[k] = scale[k] * p[k] + shift[k];
    return q;
  };
  // n . x <= c with x = (y - b) / s becomes sum (n_k / s_k) y_k <= c + sum n_k b_k / s_k.
  std::vector<Half_space> physical;
  const Convex_polytope lattice_parent = polytope(parent);
  for (const auto& h : lattice_parent.half_spaces()) {
    Half_space g{{0, 0, 0}, h.offset};
    for (std::size_t k = 0; k < 3; ++k) {
      g.normal[k] = h.normal[k] / scale[k];
      g.offset += h.normal[k] * shift[k] / scale[k];
    }
    physical.push_back(g);
  }
  const Convex_polytope physical_parent(physical);
  const Rational_point lo = map_point(to_rational(parent.box.min)), hi = map_point(to_rational(parent.box.max));
  const Axis_set axes = smallest_closed_superset(parent, *testing::nonempty_axis_set());
  for (const auto& c : split(parent, axes)) {
    const Rational_point clo = map_point(to_rational(c.box.min)), chi = map_point(to_rational(c.box.max));
    for (std::size_t k = 0; k < 3; ++k) {
      const Rational mid = (lo[k] + hi[k]) / 2;
      if (axes.contains(static_cast<int>(k)))
        RC_ASSERT((clo[k] == lo[k] && chi[k] == mid) || (clo[k] == mid && chi[k] == hi[k]));
      else
        RC_ASSERT(clo[k] == lo[k] && chi[k] == hi[k]);
    }
    std::vector<Rational_point> expected;
    for (const auto& v : vertices(c)) expected.push_back(map_point(to_rational(v)));
    std::sort(expected.begin(), expected.end());
    RC_ASSERT(physical_parent.intersection(Convex_polytope::box(clo, chi)).vertices() == expected);
  }
}

}  // namespace
}  // namespace metree

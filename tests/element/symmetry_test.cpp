// The 48 cube symmetries form a group, and their actions on corners, axes and the lattice agree.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>

#include "metree/element.hpp"
#include "metree/testing/generators.hpp"

using namespace metree::element;

namespace metree {
namespace {

TEST(Symmetry, FortyEightDistinctCornerActions) {
  std::set<std::array<int, 8>> actions;
  int rotations = 0;
  for (int i = 0; i < cube_symmetry_count; ++i) {
    const auto s = Cube_symmetry::from_index(i);
    std::array<int, 8> images{};
    std::set<int> distinct;
    for (int c = 0; c < 8; ++c) distinct.insert(images[static_cast<std::size_t>(c)] = s.apply_to_corner(c));
    EXPECT_EQ(distinct.size(), 8u);
    actions.insert(images);
    rotations += s.parity() > 0;
  }
  EXPECT_EQ(actions.size(), 48u);
  EXPECT_EQ(rotations, 24);
  EXPECT_EQ(Cube_symmetry::from_index(0).to_string(), "(x,y,z) <- (u,v,w)");
}

// SYM-1: composition is associative, 0 is the identity, inverse inverts.
RC_GTEST_PROP(Symmetry, GroupLaws, ()) {
  const auto a = *testing::cube_symmetry(), b = *testing::cube_symmetry(), c = *testing::cube_symmetry();
  const auto id = Cube_symmetry::from_index(0);
  RC_ASSERT(a.compose(b).compose(c) == a.compose(b.compose(c)));
  RC_ASSERT(a.compose(id) == a);
  RC_ASSERT(id.compose(a) == a);
  RC_ASSERT(a.compose(a.inverse()) == id);
  RC_ASSERT(a.inverse().compose(a) == id);
  RC_ASSERT(a.compose(b).parity() == a.parity() * b.parity());
}

// SYM-2: every action is a group action: (a o b)(x) = a(b(x)) on corners, axes and lattice points.
RC_GTEST_PROP(Symmetry, ActionsAreHomomorphisms, ()) {
  const auto a = *testing::cube_symmetry(), b = *testing::cube_symmetry();
  const int corner = *testing::uniform_in_range(0, 8);
  RC_ASSERT(a.compose(b).apply_to_corner(corner) == a.apply_to_corner(b.apply_to_corner(corner)));
  const Axis_set axes = *testing::nonempty_axis_set();
  RC_ASSERT(a.compose(b).push_axes(axes) == a.push_axes(b.push_axes(axes)));
  RC_ASSERT(a.pull_axes(a.push_axes(axes)) == axes);
  const auto c = rc::gen::inRange<Lattice_coordinate>(-1000000, 1000000);
  const Lattice_point p{{*c, *c, *c}};
  RC_ASSERT(a.compose(b).apply_to_lattice(p) == a.apply_to_lattice(b.apply_to_lattice(p)));
}

// SYM-3: the lattice action maps a box's corner c to the image box's corner a(c): the corner action
// is the lattice action seen in unit coordinates.
RC_GTEST_PROP(Symmetry, LatticeActionMatchesCornerAction, ()) {
  const auto a = *testing::cube_symmetry();
  const Lattice_box box = *testing::lattice_box();
  const int corner = *testing::uniform_in_range(0, 8);
  const Element image = transformed(Element{Element_type::brick, 0, box}, a);
  RC_ASSERT(a.apply_to_lattice(box.corner(corner)) == image.box.corner(a.apply_to_corner(corner)));
}

}  // namespace
}  // namespace metree

// Properties of the fitted macro-grid (docs/geometry.md, "Properties of the macro-grid") on random
// devices - boxes on random rational coordinates, extrusions with slanted sides, pyramids where two
// slanted families meet - and on every bundled example: FIT-INSIDE, FIT-FACES and FIT-CONFORM
// (macro_grid_oracles.hpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <filesystem>

#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/testing/generators.hpp"
#include "metree/testing/macro_grid_oracles.hpp"

using namespace metree::element;
using namespace metree::geometry;

namespace metree {
namespace {

namespace fs = std::filesystem;

// The fit of `d`, or nothing when the grid closure reaches its (small) line limit (Figure 12).
std::optional<Macro_grid> fit_or_limit(const Device& d) {
  Fit_options options;
  options.grid.max_lines_per_axis = 64;
  try {
    return fit_device(d, options);
  } catch (const Limit_error&) {
    return std::nullopt;
  }
}

template <typename Oracle>
void check_random(const rc::Gen<Device>& devices, Oracle&& oracle) {
  const Device d = *devices;
  const auto g = fit_or_limit(d);
  if (!g) RC_DISCARD("grid closure reached the line limit (Figure 12)");
  RC_TAG(g->elements.size() < 10 ? "under 10 macro-elements" : g->elements.size() < 50 ? "10 to 49" : "50 or more");
  if (const auto violation = oracle(d, *g)) RC_FAIL(*violation);
}

auto inside_oracle = [](const Device& d, const Macro_grid& g) { return testing::inside_violation(d, g); };
auto faces_oracle = [](const Device& d, const Macro_grid& g) { return testing::boundary_faces_violation(d, g); };
auto conform_oracle = [](const Device&, const Macro_grid& g) { return testing::face_to_face_violation(g); };
auto nested_oracle = [](const Device&, const Macro_grid& g) { return testing::nested_faces_violation(g); };

// FIT-INSIDE
RC_GTEST_PROP(MacroGrid, BoxesTileTheirRegions, ()) { check_random(testing::box_device(), inside_oracle); }
RC_GTEST_PROP(MacroGrid, SlantedExtrusionsTileTheirRegions, ()) { check_random(testing::slanted_extrusion_device(), inside_oracle); }
RC_GTEST_PROP(MacroGrid, PyramidsTileTheirRegions, ()) { check_random(testing::pyramid_device(), inside_oracle); }

// FIT-FACES
RC_GTEST_PROP(MacroGrid, BoxFacesAreUnionsOfElementFaces, ()) { check_random(testing::box_device(), faces_oracle); }
RC_GTEST_PROP(MacroGrid, SlantedExtrusionFacesAreUnionsOfElementFaces, ()) { check_random(testing::slanted_extrusion_device(), faces_oracle); }
RC_GTEST_PROP(MacroGrid, PyramidFacesAreUnionsOfElementFaces, ()) { check_random(testing::pyramid_device(), faces_oracle); }

// FIT-CONFORM (after the diagonal cuts, docs/geometry.md "Face to face") and FIT-NESTED for all three.
RC_GTEST_PROP(MacroGrid, BoxesAreFaceToFace, ()) { check_random(testing::box_device(), conform_oracle); }
RC_GTEST_PROP(MacroGrid, SlantedExtrusionsAreFaceToFace, ()) { check_random(testing::slanted_extrusion_device(), conform_oracle); }
RC_GTEST_PROP(MacroGrid, PyramidsAreFaceToFace, ()) { check_random(testing::pyramid_device(), conform_oracle); }
RC_GTEST_PROP(MacroGrid, SlantedExtrusionFacesAreNested, ()) { check_random(testing::slanted_extrusion_device(), nested_oracle); }
RC_GTEST_PROP(MacroGrid, PyramidFacesAreNested, ()) { check_random(testing::pyramid_device(), nested_oracle); }

// The shrunk counterexample of FIT-CONFORM for slanted extrusions before the diagonal cuts: an oxide
// extruded along x over [0, 1] whose (y, z) polygon has the slanted side (2, 0) - (1, 1), and a box beyond
// its end face x = 1. In the cell [1, 2] x [1, 2] x [0, 1] the box is one brick; in the cell before it
// the oxide is the prism under the slanted side. The cut patterns decompose every cell on its own, so
// the brick's square face x = 1 meets the prism's triangle in one half and nothing in the other.
Device brick_beside_a_prism_triangle() {
  Device d;
  d.regions = {Region{"oxide", "Oxide", Extrusion_shape{0, 0, 1, {{0, 0}, {2, 0}, {1, 1}, {0, 1}}}, {}},
               Region{"substrate", "Silicon", Box_shape{{0, 0, -2}, {1, 2, 0}}, {}},
               Region{"end", "Oxide", Box_shape{{1, 0, 0}, {2, 2, 1}}, {}}};
  return d;
}

TEST(MacroGrid, ABrickBesideAPrismTriangleIsCutAlongItsDiagonal) {
  const Device d = brick_beside_a_prism_triangle();
  const Macro_grid g = fit_device(d);
  EXPECT_EQ(testing::face_to_face_violation(g), std::nullopt);
  EXPECT_EQ(testing::inside_violation(d, g), std::nullopt);
  EXPECT_EQ(testing::boundary_faces_violation(d, g), std::nullopt);
  // Without the cuts the grid is nested but not face to face: the brick against the triangle.
  Macro_grid uncut = g;
  uncut.elements.clear();
  for (const auto& m : g.elements) {
    const bool is_cut_brick = m.element.type == Element_type::prism && d.regions[m.region].name == "end";
    if (!is_cut_brick) uncut.elements.push_back(m);
    else if (uncut.elements.empty() || uncut.elements.back().element.box != m.element.box ||
             uncut.elements.back().element.type != Element_type::brick)
      uncut.elements.push_back({Element{Element_type::brick, 0, m.element.box}, m.region});
  }
  const auto violation = testing::face_to_face_violation(uncut);
  ASSERT_TRUE(violation.has_value());
  EXPECT_NE(violation->find("brick"), std::string::npos) << *violation;
  EXPECT_NE(violation->find("prism"), std::string::npos) << *violation;
  EXPECT_EQ(testing::nested_faces_violation(uncut), std::nullopt);
  // The cut is the one the grid needs: cutting the bricks again changes nothing.
  auto elements = g.elements;
  EXPECT_EQ(cut_bricks_along_neighbour_diagonals(elements), 0u);
  EXPECT_EQ(cut_bricks_along_neighbour_diagonals(uncut.elements), 1u);
  EXPECT_EQ(uncut.elements, g.elements);
}

TEST(MacroGrid, EveryExampleSatisfiesTheThreeProperties) {
  const fs::path examples = fs::path(__FILE__).parent_path().parent_path().parent_path() / "examples";
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(examples)) {  // examples/paper/ too
    if (!entry.is_regular_file()) continue;
    SCOPED_TRACE(entry.path().string());
    const Device d = read_device_file(entry.path().string());
    const Macro_grid g = fit_device(d);
    EXPECT_EQ(testing::inside_violation(d, g), std::nullopt);
    EXPECT_EQ(testing::boundary_faces_violation(d, g), std::nullopt);
    EXPECT_EQ(testing::face_to_face_violation(g), std::nullopt);
    ++count;
  }
  EXPECT_GE(count, 11);
}

}  // namespace
}  // namespace metree

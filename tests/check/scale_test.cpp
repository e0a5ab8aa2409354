// The global checks use the exact box hierarchy, not all pairs: a grid of 12^3 bricks and its 10368 Kuhn
// tetrahedra are checked in seconds (all pairs would be 2 * 10^7 exact sphere tests for the tetrahedra).
#include <gtest/gtest.h>

#include <chrono>

#include "metree/testing/check_generators.hpp"
#include "metree/check.hpp"

namespace metree::check {
namespace {

TEST(CheckerScale, TwelveCubedBricksAndTheirTetrahedra) {
  std::array<std::vector<Rational>, 3> lines;
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (long i = 0; i <= 12; ++i) lines[axis].push_back(make_rational(i * i + 3 * i * static_cast<long>(axis + 1), 7));
  const Mesh bricks = testing::brick_mesh(lines);
  const Mesh tets = testing::kuhn_mesh(bricks);
  for (const Mesh* mesh : {&bricks, &tets}) {
    const auto start = std::chrono::steady_clock::now();
    const Check_report report = check_mesh(*mesh);
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    EXPECT_TRUE(report.admissible());
    std::cout << mesh->cells.size() << " cells, " << mesh->points.size() << " points: " << seconds.count() << " s\n";
  }
}

}  // namespace
}  // namespace metree::check

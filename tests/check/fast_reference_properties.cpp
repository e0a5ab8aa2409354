// The fast checkers against the reference (metree/check/reference.hpp): on exact Delaunay meshes, tensor
// grids of bricks and their Kuhn tetrahedra (cospherical everywhere), each moved to coordinates that take
// every exact path of the predicates (small lattices, 512-bit lattices, rationals beyond any lattice) and
// then broken by random mutations, the reports are equal field for field, with one thread and with three
// (CHK-FAST-1, CHK-FAST-2).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <set>

#include "metree/check.hpp"
#include "metree/check/reference.hpp"
#include "metree/kernel/predicates.hpp"
#include "metree/testing/check_generators.hpp"

namespace metree::check {
namespace {

Rational power_of_two(int exponent) {
  Rational r = 1;
  if (exponent >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(exponent));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-exponent));
  return r;
}

/// A similarity x -> s x + t: it keeps every sphere, plane and orientation, and moves the coordinates to
/// a chosen representation.
void move_to_representation(Mesh& mesh) {
  enum class Kind { unchanged, decimals, near_256_bound, near_512_bound, beyond_lattice };
  const Kind kind = *rc::gen::element(Kind::unchanged, Kind::decimals, Kind::near_256_bound, Kind::near_512_bound, Kind::beyond_lattice);
  Rational scale = 1, shift = 0;
  switch (kind) {
    case Kind::unchanged: return;
    case Kind::decimals: scale = make_rational(1, 1000), shift = make_rational(12345, 100); break;
    case Kind::near_256_bound: scale = power_of_two(30) + 7, shift = power_of_two(37) + 11; break;
    case Kind::near_512_bound: scale = power_of_two(70) + Rational(mpz_class("6764664837495617895")), shift = power_of_two(77); break;
    case Kind::beyond_lattice: scale = power_of_two(-170) * 3, shift = 1; break;
  }
  for (Rational_point& p : mesh.points)
    for (Rational& x : p) x = x * scale + shift;
}

/// Random damage: points moved a little or to the neighbouring double, vertices swapped, cells removed,
/// duplicated or relabelled, a duplicate of a vertex added.
void mutate(Mesh& mesh) {
  const int count = *rc::gen::inRange(0, 4);
  for (int i = 0; i < count && !mesh.cells.empty(); ++i) {
    const auto cell = *rc::gen::inRange<std::size_t>(0, mesh.cells.size());
    const auto point = *rc::gen::inRange<std::size_t>(0, mesh.points.size());
    const auto axis = *rc::gen::inRange<std::size_t>(0, 3);
    switch (*rc::gen::inRange(0, 7)) {
      case 0: mesh.points[point][axis] += make_rational(*rc::gen::inRange(-3, 4), 7); break;
      case 1: mesh.points[point][axis] = Rational(std::nextafter(mesh.points[point][axis].get_d(), 1e300)); break;
      case 2: std::swap(mesh.cells[cell].vertices[0], mesh.cells[cell].vertices[1]); break;
      case 3: mesh.cells.erase(mesh.cells.begin() + static_cast<std::ptrdiff_t>(cell)); break;
      case 4: mesh.cells.push_back(mesh.cells[cell]); break;
      case 5: mesh.cells[cell].region = 1 - std::min<std::uint32_t>(mesh.cells[cell].region, 1); break;
      case 6: mesh.points.push_back(mesh.points[mesh.cells[cell].vertices[0]]); break;
    }
  }
  mesh.region_names.clear();
}

/// Distinct points p / q with |p| <= bound spanning space. (No retry loop: it keeps shrinking finite.)
std::vector<Rational_point> point_set(std::size_t max_count, long bound, long max_denominator) {
  const auto count = *rc::gen::inRange<std::size_t>(5, max_count + 1);
  const long denominator = *rc::gen::inRange(1L, max_denominator + 1);
  std::set<Rational_point> points;
  for (std::size_t i = 0; i < count; ++i) {
    Rational_point p;
    for (Rational& x : p) x = make_rational(*rc::gen::inRange(-bound, bound + 1), denominator);
    points.insert(p);
  }
  std::vector<Rational_point> result(points.begin(), points.end());
  RC_PRE(result.size() >= 4 && affine_dimension(result) == 3);
  return result;
}

Mesh any_mesh() {
  switch (*rc::gen::inRange(0, 3)) {
    case 0: return testing::delaunay_mesh(point_set(16, 2, 1));
    case 1: return testing::delaunay_mesh(point_set(20, 1000, 7));
    default: {
      const auto lines = *testing::grid_lines(1, 2);
      const std::size_t bricks = (lines[0].size() - 1) * (lines[1].size() - 1) * (lines[2].size() - 1);
      const Mesh grid = testing::brick_mesh(lines, *rc::gen::container<std::vector<std::uint32_t>>(bricks, rc::gen::inRange(0u, 2u)));
      return *rc::gen::arbitrary<bool>() ? grid : testing::kuhn_mesh(grid);
    }
  }
}

void expect_equal_reports(const Mesh& mesh) {
  Conformity_options options;
  if (*rc::gen::arbitrary<bool>()) options.domain_volume = 1;
  const Check_report reference = reference::check_mesh(mesh, options);
  RC_ASSERT(check_mesh(mesh, options, 1) == reference);
  RC_ASSERT(check_mesh(mesh, options, 3) == reference);
}

// CHK-FAST-1: equal reports on valid meshes in every representation.
RC_GTEST_PROP(FastChecker, EqualsTheReferenceOnMeshesInEveryRepresentation, ()) {
  Mesh mesh = any_mesh();
  move_to_representation(mesh);
  RC_TAG(static_cast<int>(predicates::Point_set(mesh.points).exact_path()));
  expect_equal_reports(mesh);
}

// CHK-FAST-2: equal reports after damage (every kind of violation occurs).
RC_GTEST_PROP(FastChecker, EqualsTheReferenceOnDamagedMeshes, ()) {
  Mesh mesh = any_mesh();
  move_to_representation(mesh);
  mutate(mesh);
  RC_TAG(reference::check_mesh(mesh).admissible() ? "admissible" : "violations");
  expect_equal_reports(mesh);
}

}  // namespace
}  // namespace metree::check

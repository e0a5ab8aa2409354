// The fast assemble_voronoi_surfaces against its reference (docs/voronoi.md, "The fast path"): the very
// same Box_data - rationals, rows, order - or the very same Input_error, on every kind of mesh the fast
// path treats differently: the pipeline's meshes, tensor grids, cells whose coordinate differences reach
// each integer type's bit bound, and meshes off any small lattice, which it hands to the reference.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdint>
#include <string>
#include <variant>

#include "metree/kernel/errors.hpp"
#include "metree/tessellate.hpp"
#include "metree/testing/column_meshes.hpp"
#include "metree/testing/pipeline_cases.hpp"
#include "metree/testing/sample_mesh.hpp"
#include "metree/voronoi.hpp"
#include "metree/voronoi/reference.hpp"

namespace metree {
namespace {

using namespace metree::testing;

/// The box data, or the message of the Input_error thrown instead.
using Outcome = std::variant<Box_data, std::string>;

template <class Assemble>
Outcome outcome(const Assemble& assemble, const Mesh& mesh) {
  try {
    return assemble(mesh);
  } catch (const Input_error& e) {
    return std::string(e.what());
  }
}

/// VOR-FAST-1: the fast path's outcome is the reference's, on one thread and on three (each sums its
/// own range of cells).
void check_fast_is_reference(const Mesh& mesh) {
  const Outcome fast = outcome([](const Mesh& m) { return voronoi::assemble_voronoi_surfaces(m); }, mesh);
  const Outcome threaded = outcome([](const Mesh& m) { return voronoi::assemble_voronoi_surfaces(m, 3); }, mesh);
  RC_ASSERT(threaded == fast);
  const Outcome reference = outcome([](const Mesh& m) { return voronoi::reference::assemble_voronoi_surfaces(m); }, mesh);
  RC_CLASSIFY(std::holds_alternative<std::string>(reference), "refused");
  RC_ASSERT(fast == reference);
}

// VOR-FAST-1 on the random devices of voronoi_properties.cpp, their regions merged, and cut into
// tetrahedra (degenerate edges, cospherical tetrahedra).
RC_GTEST_PROP(VoronoiFast, EqualsTheReferenceOnMeshedDevices, ()) {
  const Meshed_case r = mesh_case(*pipeline_case(4));
  RC_PRE(!r.limit_reached);
  check_fast_is_reference(r.mesh);
  Mesh merged = r.mesh;
  for (Cell& cell : merged.cells) cell.region = 0;
  check_fast_is_reference(merged);
  check_fast_is_reference(tessellate::cut_into_tetrahedra(r.mesh));
}

RC_GTEST_PROP(VoronoiFast, EqualsTheReferenceOnColumnMeshes, ()) {
  const Mesh mesh = random_column_mesh();
  check_fast_is_reference(mesh);
  check_fast_is_reference(tessellate::cut_into_tetrahedra(mesh));
}

RC_GTEST_PROP(VoronoiFast, EqualsTheReferenceOnTheSampleUnderAnyNumbering, ()) {
  const Mesh sample = sample_mesh();
  check_fast_is_reference(renumbered(sample, random_numbering(sample.points.size())));
}

/// An integer in [0, 2^bits), drawn mostly at its ends, where the bounds are reached.
std::int64_t extreme_offset(int bits) {
  const std::int64_t top = (std::int64_t{1} << bits) - 1;
  switch (*rc::gen::inRange(0, 4)) {
    case 0: return 0;
    case 1: return top;
    case 2: return top - *rc::gen::inRange<std::int64_t>(0, 4);
    default: return *rc::gen::inRange<std::int64_t>(0, top);
  }
}

/// x / denominator, lowest terms.
Rational fraction(std::int64_t x, long denominator) {
  Rational r{mpz_class(static_cast<long>(x)), mpz_class(denominator)};
  r.canonicalize();
  return r;
}

/// Coordinates origin + [0, 2^bits) over a denominator: the differences of two reach 2^bits - 1.
struct Coordinates_of_bits {
  int bits;
  long denominator = *rc::gen::element(1L, 3L, 1024L, 5L * 4096L);
  std::int64_t origin = *rc::gen::element<std::int64_t>(0, -(std::int64_t{1} << (bits - 1)));

  Rational at(std::int64_t offset) const { return fraction(origin + offset, denominator); }
  Rational_point random_point() const { return {at(extreme_offset(bits)), at(extreme_offset(bits)), at(extreme_offset(bits))}; }
};

/// A random tetrahedron (often flat, then refused).
Mesh tetrahedron_of_bits(const Coordinates_of_bits& x) {
  Mesh mesh;
  add_cell(mesh, Cell_type::tetrahedron, {x.random_point(), x.random_point(), x.random_point(), x.random_point()});
  return mesh;
}

/// A hexahedron, a prism and a pyramid on the corners of a random box (so cospherical).
Mesh box_cells_of_bits(const Coordinates_of_bits& x) {
  Rational_point lo = x.random_point(), hi = x.random_point();
  for (std::size_t i = 0; i < 3; ++i) {
    if (lo[i] == hi[i]) hi[i] = x.at(lo[i] == x.at(0) ? 1 : 0);
    if (hi[i] < lo[i]) std::swap(lo[i], hi[i]);
  }
  const std::vector<Rational_point> c = box_corners(lo, hi);
  Mesh mesh;
  add_cell(mesh, Cell_type::hexahedron, c);
  add_cell(mesh, Cell_type::prism, {c[0], c[1], c[3], c[4], c[5], c[7]}, 1);  // the half below a diagonal plane
  add_cell(mesh, Cell_type::pyramid, {c[0], c[1], c[2], c[3], c[6]}, 2);     // the base z = lo, the apex a top corner
  return mesh;
}

// VOR-FAST-2: at and past each integer type's bound on a cell's coordinate differences (14 and 30 bits,
// docs/voronoi.md), at the lattice's bound of 62 bits and past it (the reference's path).
RC_GTEST_PROP(VoronoiFast, EqualsTheReferenceAtTheBitBounds, ()) {
  const Coordinates_of_bits x{*rc::gen::element(13, 14, 15, 29, 30, 31, 61, 62, 63)};
  RC_TAG(x.bits);
  check_fast_is_reference(tetrahedron_of_bits(x));
  check_fast_is_reference(box_cells_of_bits(x));
}

// VOR-FAST-3: off the lattice - a device moved by 2^100 / 3 (the lattice would need 102 bits) or by one
// over a 300-bit denominator (no common denominator is tried) - the data are the reference's, and, since
// box data do not change under translation, the unmoved device's.
RC_GTEST_PROP(VoronoiFast, OffTheLatticeTheDataAreTheReferences, ()) {
  const Pipeline_case c = *pipeline_case(2);
  const Meshed_case r = mesh_case(c);
  RC_PRE(!r.limit_reached);
  const bool far = *rc::gen::arbitrary<bool>();
  RC_TAG(far ? "moved by 2^100 / 3" : "moved by 1 / (2^300 + 1)");
  Rational shift = far ? Rational(mpz_class(1) << 100, 3) : Rational(1, (mpz_class(1) << 300) + 1);
  shift.canonicalize();
  Mesh moved = r.mesh;
  for (Rational_point& p : moved.points)
    for (Rational& x : p) x += shift;
  check_fast_is_reference(moved);
  RC_ASSERT(voronoi::assemble_voronoi_surfaces(moved) == voronoi::assemble_voronoi_surfaces(r.mesh));
}

}  // namespace
}  // namespace metree

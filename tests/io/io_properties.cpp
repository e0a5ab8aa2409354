// Round trips (RapidCheck): write then read gives the same Mesh, exactly, for random small meshes.
// IO-1  read_msh(write_msh(m, v)) == m for both versions, when the coordinates are dyadic (%.17g exact)
// IO-2  read_vtu(write_vtu(m)) == m, under the same condition
// IO-3  with points.csv beside the file, any rational coordinates come back exactly (read_mesh_file)
// IO-4  binary MSH 4.1 and 2.2 in either byte order read back as the mesh (tests/io/binary_writers.hpp)
// IO-5  VTU in every encoding (inline base64, appended raw or base64, zlib, UInt32 or UInt64 headers,
//       either byte order) reads back as the mesh
// IO-6  points.csv's doubles are printf's %.17g of MPFR's nearest double, for rationals of any width
// IO-7  tagged_faces (sorted flat keys) equals its reference (a map from vertex sets), face for face
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <mpfr.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "binary_writers.hpp"
#include "metree/io.hpp"

namespace metree::io {
namespace {

/// Random cells of every type over random points (validate_mesh holds; conformity is not needed to
/// round-trip): k/2^m coordinates, or any rationals when `dyadic` is false; every region named.
rc::Gen<Mesh> random_mesh(bool dyadic) {
  return rc::gen::exec([dyadic] {
    Mesh mesh;
    const auto n = *rc::gen::inRange<std::size_t>(8, 24);
    for (std::size_t i = 0; i < n; ++i) {
      Rational_point p;
      for (auto& x : p)
        x = dyadic ? make_rational(*rc::gen::inRange(-64, 65), 1L << *rc::gen::inRange(0, 10))
                   : make_rational(*rc::gen::inRange(-1000, 1001), *rc::gen::inRange(1, 50));
      mesh.points.push_back(p);
    }
    const auto regions = *rc::gen::inRange<std::uint32_t>(1, 5);
    for (std::uint32_t r = 0; r < regions; ++r)
      mesh.region_names.push_back(*rc::gen::nonEmpty(rc::gen::container<std::string>(rc::gen::elementOf(std::string("abz_09-.")))));
    const auto m = *rc::gen::inRange<std::size_t>(1, 12);
    for (std::size_t c = 0; c < m; ++c) {
      Cell cell{*rc::gen::elementOf(all_cell_types), {}, *rc::gen::inRange<std::uint32_t>(0, regions)};
      for (std::size_t v = 0; v < vertex_count(cell.type); ++v) cell.vertices.push_back(*rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(n)));
      mesh.cells.push_back(cell);
    }
    return mesh;
  });
}

/// tagged_faces as first written: a map from each sorted vertex set to its faces, in order of appearance.
std::vector<Tagged_face> tagged_faces_reference(const Mesh& mesh) {
  std::map<std::vector<std::uint32_t>, std::vector<Face_ref>> sharing;
  std::vector<std::vector<std::uint32_t>> order;
  for (std::uint32_t c = 0; c < mesh.cells.size(); ++c)
    for (std::uint8_t f = 0; f < cell_faces(mesh.cells[c].type).size(); ++f) {
      std::vector<std::uint32_t> key = face_vertices(mesh, {c, f});
      std::sort(key.begin(), key.end());
      auto& cells = sharing[key];
      if (cells.empty()) order.push_back(key);
      cells.push_back({c, f});
    }
  std::vector<Tagged_face> faces;
  for (const auto& key : order) {
    const auto& refs = sharing.at(key);
    if (refs.size() == 1) {
      faces.push_back({refs[0], Face_kind::boundary, mesh.cells[refs[0].cell].region, 0});
    } else if (refs.size() == 2) {
      const std::uint32_t a = mesh.cells[refs[0].cell].region, b = mesh.cells[refs[1].cell].region;
      if (a == b) continue;
      faces.push_back({a < b ? refs[0] : refs[1], Face_kind::interface, std::min(a, b), std::max(a, b)});
    }
  }
  return faces;
}

bool same_faces(const std::vector<Tagged_face>& a, const std::vector<Tagged_face>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Tagged_face& x, const Tagged_face& y) {
    return x.face == y.face && x.kind == y.kind && x.region == y.region && x.other_region == y.other_region;
  });
}

RC_GTEST_PROP(IoProperties, TaggedFacesEqualTheReference, ()) {  // IO-7
  Mesh mesh = *random_mesh(true);
  // Cells over the first few points only, so that faces are often shared by two cells or more.
  const auto few = *rc::gen::inRange<std::uint32_t>(4, 7);
  for (Cell& c : mesh.cells)
    for (auto& v : c.vertices) v %= few;
  const auto faces = tagged_faces(mesh);
  RC_CLASSIFY(std::any_of(faces.begin(), faces.end(), [](const Tagged_face& f) { return f.kind == Face_kind::interface; }),
              "has an interface face");
  RC_ASSERT(same_faces(faces, tagged_faces_reference(mesh)));
}

RC_GTEST_PROP(IoProperties, MshRoundTrips, ()) {  // IO-1
  const Mesh mesh = *random_mesh(true);
  for (const Cell& c : mesh.cells) RC_CLASSIFY(c.type == Cell_type::pyramid, "has a pyramid");
  RC_ASSERT(read_msh(write_msh(mesh, Msh_version::v4_1), "a.msh") == mesh);
  RC_ASSERT(read_msh(write_msh(mesh, Msh_version::v2_2), "a.msh") == mesh);
}

RC_GTEST_PROP(IoProperties, VtuRoundTrips, ()) {  // IO-2
  const Mesh mesh = *random_mesh(true);
  RC_ASSERT(read_vtu(write_vtu(mesh), "a.vtu") == mesh);
}

RC_GTEST_PROP(IoProperties, PointsCsvMakesAnyRationalExact, ()) {  // IO-3
  const Mesh mesh = *random_mesh(false);
  const auto dir = std::filesystem::temp_directory_path() / ("metree-io-" + std::to_string(::getpid()));
  write_directory_atomically(dir, {{"mesh.msh", write_msh(mesh)}, {"mesh.vtu", write_vtu(mesh)}, {"points.csv", write_points_csv(mesh)}});
  const Mesh msh = read_mesh_file(dir / "mesh.msh");
  const Mesh vtu = read_mesh_file(dir / "mesh.vtu");
  std::filesystem::remove_all(dir);
  RC_ASSERT(msh == mesh);
  RC_ASSERT(vtu == mesh);
}

/// A random rational whose numerator and denominator have up to `bits` bits.
Rational wide_rational(int bits) {
  const auto part = [bits](bool positive) {
    mpz_class z = 0;
    const int width = *rc::gen::inRange(1, bits + 1);
    for (int b = 0; b < width; b += 30) z = (z << 30) + *rc::gen::inRange(0, 1 << 30);
    z >>= (width + 29) / 30 * 30 - width;
    return positive ? z + 1 : z;
  };
  Rational q(part(false), part(true));
  q.canonicalize();
  return *rc::gen::arbitrary<bool>() ? -q : q;
}

std::string nearest_double_text(const Rational& q) {
  mpfr_t nearest;
  mpfr_init2(nearest, 53);
  mpfr_set_q(nearest, q.get_mpq_t(), MPFR_RNDN);
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", mpfr_get_d(nearest, MPFR_RNDN));
  mpfr_clear(nearest);
  return buffer;
}

RC_GTEST_PROP(IoProperties, CsvDoublesAreTheNearestOnes, ()) {  // IO-6
  Mesh mesh;
  const int bits = *rc::gen::elementOf(std::vector<int>{20, 53, 54, 120});
  for (int i = 0; i < 8; ++i) mesh.points.push_back({wide_rational(bits), wide_rational(bits), wide_rational(bits)});
  std::istringstream csv(write_points_csv(mesh));
  std::string line;
  std::getline(csv, line);  // the header
  for (const Rational_point& p : mesh.points) {
    std::getline(csv, line);
    std::istringstream row(line);
    std::string field;
    std::getline(row, field, ',');  // i
    for (const Rational& x : p) {
      std::getline(row, field, ',');
      RC_ASSERT(field == nearest_double_text(x));
    }
  }
}

/// q in lowest terms as "n" or "n/d", written by the test: the numerator and denominator's gcd taken
/// out by hand, then GMP's decimal digits.
std::string lowest_terms_text(const Rational& q) {
  mpz_class num = q.get_num(), den = q.get_den(), g;
  if (den < 0) num = -num, den = -den;
  mpz_gcd(g.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  num /= g, den /= g;
  return den == 1 ? num.get_str() : num.get_str() + "/" + den.get_str();
}

/// q with its numerator and denominator multiplied by k (k != 0): the same value, not in lowest terms
/// for |k| > 1 or k < 0 (GMP keeps what it is given until canonicalize).
Rational scaled_parts(const Rational& q, long k) {
  Rational r;
  r.get_num() = q.get_num() * k;
  r.get_den() = q.get_den() * k;
  return r;
}

RC_GTEST_PROP(IoProperties, CsvExactFieldsAreInLowestTerms, ()) {  // IO-8
  Mesh mesh;
  std::vector<Rational_point> values;
  const int bits = *rc::gen::elementOf(std::vector<int>{3, 40, 64, 200});
  for (int i = 0; i < 6; ++i) {
    Rational_point p{wide_rational(bits), wide_rational(bits), wide_rational(bits)};
    values.push_back(p);
    for (Rational& x : p) x = scaled_parts(x, *rc::gen::element(1L, 1L, 2L, 6L, -1L, -3L));
    mesh.points.push_back(p);
  }
  std::istringstream csv(write_points_csv(mesh));
  std::string line;
  std::getline(csv, line);  // the header
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::getline(csv, line);
    std::istringstream row(line);
    std::string field;
    std::getline(row, field, ',');
    RC_ASSERT(field == std::to_string(i));
    for (int k = 0; k < 3; ++k) std::getline(row, field, ',');  // the doubles (IO-6)
    for (const Rational& x : values[i]) {
      std::getline(row, field, ',');
      RC_ASSERT(field == lowest_terms_text(x));
    }
  }
}

RC_GTEST_PROP(IoProperties, BinaryMshRoundTrips, ()) {  // IO-4
  const Mesh mesh = *random_mesh(true);
  const bool v4 = *rc::gen::arbitrary<bool>(), big_endian = *rc::gen::arbitrary<bool>();
  RC_TAG(v4 ? "4.1" : "2.2", big_endian ? "big-endian" : "little-endian");
  RC_ASSERT(read_msh(binary_writers::binary_msh(mesh, v4, big_endian), "a.msh") == mesh);
}

RC_GTEST_PROP(IoProperties, VtuEveryEncodingRoundTrips, ()) {  // IO-5
  const Mesh mesh = *random_mesh(true);
  binary_writers::Vtu_encoding encoding;
  encoding.appended = *rc::gen::arbitrary<bool>();
  encoding.base64 = *rc::gen::arbitrary<bool>();
  encoding.zlib = *rc::gen::arbitrary<bool>();
  encoding.uint64_header = *rc::gen::arbitrary<bool>();
  encoding.big_endian = *rc::gen::arbitrary<bool>();
  encoding.block_size = *rc::gen::inRange<std::size_t>(1, 200);
  RC_TAG(encoding.appended ? (encoding.base64 ? "appended base64" : "appended raw") : "inline", encoding.zlib ? "zlib" : "plain");
  RC_ASSERT(read_vtu(binary_writers::binary_vtu(mesh, encoding), "a.vtu") == mesh);
}

}  // namespace
}  // namespace metree::io

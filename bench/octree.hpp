#pragma once
// The benchmark's octree: one brick root over the lattice cube [0, 2^20]^3, refined isotropically at
// random, and the keys that name its leaves in p4est's coordinates so both libraries can be compared
// leaf by leaf. Nothing here includes p4est (p4est_replay.hpp keeps MPI and p4est out of this file).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "metree/balance.hpp"
#include "metree/forest/forest.hpp"

namespace metree::bench {
using namespace metree::forest;
using namespace metree::balance;


/// The root's side in lattice units: depth 20 of the lattice, p4est's root length 2^19 times two.
inline constexpr Lattice_coordinate root_side = Lattice_coordinate{1} << 20;
/// No random split below this level: p4est's octants stop at level 18 (P8EST_QMAXLEVEL), and
/// balance never goes deeper than the deepest leaf it starts from.
inline constexpr int max_random_level = 16;

/// splitmix64: tiny, fast and the same sequence on every platform (std::uniform_*_distribution is not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [0, n); the modulo bias is below 2^-40 for the sizes used here.
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  /// Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

struct Random_octree_options {
  std::size_t target_leaves = 1'000'000;
  std::uint64_t seed = 20261213;
  /// Levels 0 .. full_levels - 1 are refined everywhere (64 leaves at level 2), deeper leaves each with
  /// this probability: a branching process with mean 8 * p children per level, so neighbouring leaves
  /// end at different depths and balance has work to do everywhere.
  int full_levels = 2;
  double split_probability = 0.45;
};

/// One brick root refined across all three axes, level by level, each level's leaves visited in a
/// random order so that stopping at the target leaves no spatial bias. Stops at the first split that
/// reaches `target_leaves` (or when no leaf above max_random_level is left).
Forest make_random_octree(const Random_octree_options& options);

/// A cube leaf of the octree in p4est's coordinates: level (5 bits) and x, y, z (19 bits each, the
/// lattice coordinate halved). Ordering keys sorts by level first; only equality matters here.
using Octant_key = std::uint64_t;
Octant_key octant_key(int level, std::uint32_t x, std::uint32_t y, std::uint32_t z);
/// The key of a node that is a cube of the lattice (every extent 2^(20 - level)); false otherwise.
bool cube_key(const Forest_node& node, Octant_key& key);

/// The keys of the nodes 0 .. node_limit - 1 that were split before node_limit (their first child is
/// below it): the internal nodes of the tree as it was when it had node_limit nodes. Sorted.
std::vector<Octant_key> internal_keys(const Forest& forest, std::size_t node_limit);
/// The keys of the leaves of that tree: nodes below node_limit that were not split before it. Sorted.
std::vector<Octant_key> leaf_keys_at(const Forest& forest, std::size_t node_limit);
/// The keys of the leaves that are cubes, sorted; `non_cubes` counts the others.
std::vector<Octant_key> leaf_keys(const Forest& forest, std::size_t& non_cubes);

/// Algorithm 2 with every split across all three axes (the modified octree Omega_oct): the same
/// over-refined-edge test as metree::balance, repeated full passes. Not metree's algorithm - it is the
/// octree balance that p4est's edge balance should equal leaf for leaf (bench/README.md says why).
Balance_statistics balance_isotropic(Forest& forest);

/// How the leaves of a (possibly anisotropic) forest relate to a set of cube leaves tiling the same
/// root: each cube is located in the forest by its centre.
struct Containment {
  std::size_t cubes_inside_one_leaf = 0;  // the forest is at most as fine there
  std::size_t cubes_split_by_forest = 0;  // the forest is finer there
};
Containment compare_with_cubes(const Forest& forest, const std::vector<Octant_key>& cubes);

}  // namespace metree::bench

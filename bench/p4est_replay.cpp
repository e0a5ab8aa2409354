#include "p4est_replay.hpp"

#include <p8est.h>
#include <p8est_connectivity.h>
#include <p8est_ghost.h>

#include <algorithm>

using namespace metree::balance;

namespace metree::bench {

// octree.hpp halves lattice coordinates into p4est's: the roots must have the same depth budget.
static_assert(2 * static_cast<Lattice_coordinate>(P8EST_ROOT_LEN) == root_side);
static_assert(max_random_level <= P8EST_QMAXLEVEL);

namespace {

Octant_key key_of(const p8est_quadrant_t& q) {
  return octant_key(q.level, static_cast<std::uint32_t>(q.x), static_cast<std::uint32_t>(q.y),
                    static_cast<std::uint32_t>(q.z));
}

// p8est_refine's callback: split exactly the octants that are internal nodes of metree's tree. The
// sorted keys come in through user_pointer (p4est never touches it).
int refine_if_internal(p8est_t* p8est, p4est_topidx_t /*which_tree*/, p8est_quadrant_t* quadrant) {
  const auto& internal = *static_cast<const std::vector<Octant_key>*>(p8est->user_pointer);
  return std::binary_search(internal.begin(), internal.end(), key_of(*quadrant)) ? 1 : 0;
}

std::vector<Octant_key> leaves_of(p8est_t* p8est) {
  std::vector<Octant_key> keys;
  p8est_tree_t* tree = p8est_tree_array_index(p8est->trees, 0);
  keys.reserve(tree->quadrants.elem_count);
  for (std::size_t i = 0; i < tree->quadrants.elem_count; ++i)
    keys.push_back(key_of(*p8est_quadrant_array_index(&tree->quadrants, i)));
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

P4est_session::P4est_session(int* argc, char*** argv) {
  sc_MPI_Init(argc, argv);
  // Quiet logging: p4est's per-call statistics would interleave with the benchmark's figures.
  sc_init(sc_MPI_COMM_WORLD, 1, 1, nullptr, SC_LP_ERROR);
  p4est_init(nullptr, SC_LP_ERROR);
}

P4est_session::~P4est_session() {
  sc_finalize();
  sc_MPI_Finalize();
}

P4est_result p4est_balance_replay(const std::vector<Octant_key>& internal,
                                  const std::vector<Octant_key>& expected_leaves) {
  P4est_result result;
  p8est_connectivity_t* connectivity = p8est_connectivity_new_unitcube();
  p8est_t* p8est = p8est_new(sc_MPI_COMM_WORLD, connectivity, 0, nullptr,
                             const_cast<std::vector<Octant_key>*>(&internal));

  const Stopwatch refine;
  p8est_refine(p8est, 1, refine_if_internal, nullptr);
  result.refine = refine.elapsed();
  result.leaves_before = static_cast<std::size_t>(p8est->global_num_quadrants);
  result.replay_matches = leaves_of(p8est) == expected_leaves;

  // Edge balance: octants sharing a face or an edge differ by at most one level (p8est.h).
  const Stopwatch balance;
  p8est_balance(p8est, P8EST_CONNECT_EDGE, nullptr);
  result.balance = balance.elapsed();
  result.leaves_after = static_cast<std::size_t>(p8est->global_num_quadrants);
  result.memory_bytes = p8est_memory_used(p8est);
  result.is_balanced = p8est_is_balanced(p8est, P8EST_CONNECT_EDGE) != 0;
  result.balanced_leaves = leaves_of(p8est);

  p8est_destroy(p8est);
  p8est_connectivity_destroy(connectivity);
  return result;
}

}  // namespace metree::bench

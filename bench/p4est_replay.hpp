#pragma once
// The same octree in p4est: one p8est tree over the unit cube, refined by replaying metree's internal
// nodes, then p8est_balance with P8EST_CONNECT_EDGE. Only p4est_replay.cpp includes p4est and MPI.
#include <cstddef>
#include <vector>

#include "octree.hpp"
#include "stopwatch.hpp"

namespace metree::bench {
using namespace metree::balance;


/// MPI (Debian's p4est is built with OpenMPI), libsc and p4est for the lifetime of the object; one
/// process, so MPI only makes p4est's calls valid, it communicates nothing.
class P4est_session {
 public:
  P4est_session(int* argc, char*** argv);
  ~P4est_session();
  P4est_session(const P4est_session&) = delete;
  P4est_session& operator=(const P4est_session&) = delete;
};

struct P4est_result {
  std::size_t leaves_before = 0;  // after the replayed refinement
  std::size_t leaves_after = 0;   // after p8est_balance
  bool replay_matches = false;    // the replayed leaves are exactly metree's (by key)
  bool is_balanced = false;       // p8est_is_balanced(EDGE) after balance
  Seconds refine;
  Seconds balance;
  std::size_t memory_bytes = 0;   // p8est_memory_used after balance
  std::vector<Octant_key> balanced_leaves;  // sorted
};

/// Builds the octree whose internal nodes are `internal` (sorted keys), checks its leaves against
/// `expected_leaves` (sorted), balances it and returns the figures and the balanced leaves.
P4est_result p4est_balance_replay(const std::vector<Octant_key>& internal,
                                  const std::vector<Octant_key>& expected_leaves);

}  // namespace metree::bench

// The balance benchmark of issue 4 (bench/README.md): a random isotropic octree of about 10^6 leaves,
// balanced by metree (Algorithm 2) and, in the same run, by p4est's p8est_balance with edge balance.
// Prints figures only; it asserts nothing about time.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "anisotropic.hpp"
#include "metree/balance.hpp"
#include "octree.hpp"
#include "p4est_replay.hpp"
#include "stopwatch.hpp"

using namespace metree::element;
using namespace metree::forest;
using namespace metree::balance;

namespace {

using namespace metree;
using namespace metree::bench;

struct Options {
  Random_octree_options octree;
  std::size_t reference_leaves = 100'000;  // balance_reference is one full pass per round: quick size only
  bool isotropic = true;                   // the leaf-for-leaf comparison with p4est
  bool balance_only = false;               // metree::balance and p4est only (for perf record)
  bool anisotropic = true;                 // the doping case, anisotropic against isotropic refinement
};

[[noreturn]] void usage(const char* program, int status) {
  std::fprintf(status == 0 ? stdout : stderr,
               "usage: %s [--leaves N] [--quick] [--seed S] [--reference-leaves N] [--no-isotropic] [--no-anisotropic]\n"
               "       [--balance-only]\n"
               "  --leaves N            leaves of the random octree before balance (default 1000000)\n"
               "  --quick               --leaves 100000\n"
               "  --seed S              seed of the random refinement (default 20261213)\n"
               "  --reference-leaves N  size for balance_reference (default 100000; 0 skips it)\n"
               "  --no-isotropic        skip the isotropic Algorithm 2 compared leaf by leaf with p4est\n"
               "  --no-anisotropic      skip the doping case refined anisotropically and isotropically\n"
               "  --balance-only        metree::balance and p4est's balance, with the ratio; no checker, no\n"
               "                        agreement, no other balances (to profile: perf record ... --balance-only)\n",
               program);
  std::exit(status);  // without MPI_Finalize: OpenMPI 4.1 prints nothing when a singleton exits so (seen here)
}

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto number = [&]() -> std::size_t {
      if (i + 1 >= argc) usage(argv[0], 2);
      char* end = nullptr;
      const unsigned long long value = std::strtoull(argv[++i], &end, 10);
      if (*end != '\0') usage(argv[0], 2);
      return static_cast<std::size_t>(value);
    };
    if (arg == "--leaves")
      options.octree.target_leaves = number();
    else if (arg == "--quick")
      options.octree.target_leaves = 100'000;
    else if (arg == "--seed")
      options.octree.seed = number();
    else if (arg == "--reference-leaves")
      options.reference_leaves = number();
    else if (arg == "--no-isotropic")
      options.isotropic = false;
    else if (arg == "--no-anisotropic")
      options.anisotropic = false;
    else if (arg == "--balance-only")
      options.balance_only = true;
    else if (arg == "--help" || arg == "-h")
      usage(argv[0], 0);
    else
      usage(argv[0], 2);
  }
  return options;
}

// Peak resident set of the whole process so far (Linux reports kilobytes); it only grows, so each
// figure includes everything before it.
double peak_megabytes() {
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  return static_cast<double>(self.ru_maxrss) / 1024.0;
}

// The benchmark's cross-checks (p4est's replay and verdict, the checker, the leaf-for-leaf and node-for-node
// comparisons): each prints its answer, and any "NO" makes the exit status 1, so that a ctest at a small
// size (bench/CMakeLists.txt) fails when an implementation stops agreeing. Times are never judged.
bool all_agree = true;

const char* verdict(bool agrees) {
  all_agree = all_agree && agrees;
  return agrees ? "yes" : "NO";
}

int finish() {
  if (!all_agree) std::fprintf(stderr, "metree_balance_bench: a cross-check above answered NO\n");
  return all_agree ? 0 : 1;
}

int max_level(const Forest& forest) {
  int level = 0;
  for (const Node_index leaf : forest.leaves()) level = std::max<int>(level, forest.node(leaf).level[0]);
  return level;
}

// balance_synchronous over all leaves on one thread (it is overloaded, so it cannot be passed by name).
Balance_statistics synchronous_on_one_thread(Forest& forest) { return balance_synchronous(forest, 1); }

template <class Balance>
void print_balance(const char* name, Forest& forest, Balance run) {
  const std::size_t before = forest.leaves().size();
  const Stopwatch watch;
  const Balance_statistics s = run(forest);
  const Seconds t = watch.elapsed();
  const std::size_t after = forest.leaves().size();
  std::printf("%s: leaves %zu -> %zu, splits %zu, passes %zu, leaf checks %zu\n"
              "      cpu %.3f s (wall %.3f s), %.0f balanced leaves per cpu second\n",
              name, before, after, s.splits, s.passes, s.leaf_checks, t.cpu, t.wall,
              static_cast<double>(after) / t.cpu);
}

}  // namespace

int main(int argc, char** argv) {
  P4est_session p4est_session(&argc, &argv);  // MPI_Init before anything else touches argv
  const Options options = parse(argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // line by line into a log, as the sections take minutes
  const Random_octree_options& octree = options.octree;

  std::printf("metree balance benchmark: one brick root, random isotropic refinement (seed %llu, split probability "
              "%.2f below level %d), target %zu leaves\n",
              static_cast<unsigned long long>(octree.seed), octree.split_probability, octree.full_levels,
              octree.target_leaves);

  // 1. The octree, then metree::balance in place, so the peak memory is the forest's and the balance's.
  const Stopwatch refine_watch;
  Forest forest = make_random_octree(octree);
  const Seconds refine_seconds = refine_watch.elapsed();
  const std::size_t nodes_before = forest.node_count();
  const std::size_t leaves_before = forest.leaves().size();
  std::printf("\n== random octree\n  leaves %zu, nodes %zu, points %zu, deepest level %d, cpu %.3f s to refine\n",
              leaves_before, nodes_before, forest.point_count(), max_level(forest), refine_seconds.cpu);
  std::printf("  peak RSS %.1f MB\n", peak_megabytes());

  const Stopwatch balance_watch;
  const Balance_statistics stats = metree::balance::balance(forest);
  const Seconds metree_seconds = balance_watch.elapsed();
  const Forest_counts counts = forest.counts();
  const double metree_peak = peak_megabytes();
  std::printf("\n== metree::balance (Algorithm 2, work list)\n");
  std::printf("  leaves before %zu, after %zu (x%.2f), splits %zu, rounds %zu, leaf checks %zu\n", leaves_before,
              counts.leaves, static_cast<double>(counts.leaves) / static_cast<double>(leaves_before), stats.splits,
              stats.passes, stats.leaf_checks);
  std::printf("  cpu %.3f s (wall %.3f s), %.0f balanced leaves per cpu second (%.0f input leaves)\n",
              metree_seconds.cpu, metree_seconds.wall, static_cast<double>(counts.leaves) / metree_seconds.cpu,
              static_cast<double>(leaves_before) / metree_seconds.cpu);
  std::printf("  bytes/leaf %.1f (nodes), point table %.1f bytes/leaf, together %.1f; points %zu\n",
              counts.bytes_per_leaf, static_cast<double>(counts.point_table_bytes) / static_cast<double>(counts.leaves),
              static_cast<double>(counts.node_bytes + counts.point_table_bytes) / static_cast<double>(counts.leaves),
              counts.points);
  const double leaves = static_cast<double>(counts.leaves);
  std::printf("  in use, without the vectors' spare capacity: nodes %zu x %zu B = %.1f B/leaf, point coordinates "
              "%zu x %zu B = %.1f B/leaf\n",
              counts.nodes, sizeof(Forest_node), static_cast<double>(counts.nodes * sizeof(Forest_node)) / leaves,
              counts.points, sizeof(metree::Lattice_point),
              static_cast<double>(counts.points * sizeof(metree::Lattice_point)) / leaves);
  std::printf("  peak RSS %.1f MB, %.0f bytes per balanced leaf (the forest, grown in place, and balance's work list)\n",
              metree_peak, metree_peak * 1024 * 1024 / static_cast<double>(counts.leaves));
  std::size_t non_cubes = 0;
  std::vector<Octant_key> metree_cubes;
  if (!options.balance_only) {
    const Stopwatch check_watch;
    const std::size_t overrefined = overrefined_leaves(forest).size();
    std::printf("  1-irregular by the checker overrefined_leaves: %s (%zu over-refined leaves, cpu %.3f s)\n",
                verdict(overrefined == 0), overrefined, check_watch.elapsed().cpu);
    metree_cubes = leaf_keys(forest, non_cubes);
    std::printf("  leaves that are not cubes (split across one or two axes only): %zu of %zu\n", non_cubes,
                counts.leaves);
  }

  // 2. The same octree in p4est: metree's nodes before balance are nodes 0 .. nodes_before - 1.
  // balance only appends nodes, so those nodes still describe the tree as it was.
  const P4est_result p4 = p4est_balance_replay(internal_keys(forest, nodes_before), leaf_keys_at(forest, nodes_before));
  std::printf("\n== p4est 2.2: p8est_balance(p8est, P8EST_CONNECT_EDGE, NULL), one tree, one MPI process\n");
  std::printf("  replayed octree: %zu leaves, the same leaves as metree's: %s (cpu %.3f s to refine)\n",
              p4.leaves_before, verdict(p4.replay_matches), p4.refine.cpu);
  std::printf("  leaves before %zu, after %zu (x%.2f)\n", p4.leaves_before, p4.leaves_after,
              static_cast<double>(p4.leaves_after) / static_cast<double>(p4.leaves_before));
  std::printf("  cpu %.3f s (wall %.3f s), %.0f balanced leaves per cpu second\n", p4.balance.cpu,
              p4.balance.wall, static_cast<double>(p4.leaves_after) / p4.balance.cpu);
  std::printf("  bytes/leaf %.1f (p8est_memory_used), p8est_is_balanced(EDGE): %s\n",
              static_cast<double>(p4.memory_bytes) / static_cast<double>(p4.leaves_after),
              verdict(p4.is_balanced));
  std::printf("  ratio metree seconds / p4est seconds: %.1f (cpu), %.1f (wall)\n", metree_seconds.cpu / p4.balance.cpu,
              metree_seconds.wall / p4.balance.wall);
  std::printf("  ratio per balanced leaf (metree s/leaf over p4est s/leaf, cpu): %.1f\n",
              (metree_seconds.cpu / static_cast<double>(counts.leaves)) /
                  (p4.balance.cpu / static_cast<double>(p4.leaves_after)));
  if (options.balance_only) return finish();

  // 3. Do the two agree? metree splits an over-refined leaf only across the axes of its offending edges,
  // p4est always into eight; on an octree both must agree once metree splits into eight too.
  std::printf("\n== agreement\n");
  std::printf("  balanced leaves: metree %zu, p4est %zu: %s\n", counts.leaves, p4.leaves_after,
              counts.leaves == p4.leaves_after ? "equal" : "differ");
  if (counts.leaves != p4.leaves_after)
    std::printf("  why: both refine a leaf whose edge carries a quarter point (Definition 5; on an octree that is\n"
                "  p4est's edge balance), but metree splits it only across the axes of the offending edges (%zu\n"
                "  leaves are not cubes), p4est always into eight; the isotropic run below is the same test with\n"
                "  every split into eight.\n",
                non_cubes);
  const Containment containment = compare_with_cubes(forest, p4.balanced_leaves);
  // A slab that must be split across x near one edge is split along its whole length, where p4est splits
  // only the octant at that edge: so metree is coarser along the axes nobody asked for and finer in places.
  std::printf("  p4est's leaves inside one metree leaf %zu, cut by metree's forest %zu (metree finer there across\n"
              "  some axis: a slab split across an axis along its whole length)\n",
              containment.cubes_inside_one_leaf, containment.cubes_split_by_forest);
  std::printf("  metree leaves that are also p4est leaves: %zu\n",
              static_cast<std::size_t>(std::count_if(metree_cubes.begin(), metree_cubes.end(), [&](Octant_key k) {
                return std::binary_search(p4.balanced_leaves.begin(), p4.balanced_leaves.end(), k);
              })));
  if (options.isotropic) {
    Forest iso = make_random_octree(octree);
    print_balance("  isotropic Algorithm 2 (bench-local)", iso, balance_isotropic);
    std::size_t iso_non_cubes = 0;
    const bool same = leaf_keys(iso, iso_non_cubes) == p4.balanced_leaves && iso_non_cubes == 0;
    std::printf("  isotropic Algorithm 2 (every split into eight) equals p4est leaf for leaf: %s\n",
                verdict(same));
  }

  // 4. The other two implementations of Algorithm 2 (include/metree/balance.hpp).
  std::printf("\n== the other balances\n");
  {
    Forest sync = make_random_octree(octree);
    print_balance("  balance_synchronous", sync, synchronous_on_one_thread);
  }
  if (options.reference_leaves > 0) {
    Random_octree_options small = octree;
    small.target_leaves = std::min(octree.target_leaves, options.reference_leaves);
    Forest work = make_random_octree(small);
    Forest reference = work, synchronous = work, synchronous_reference = work;
    std::printf("  at %zu leaves:\n", small.target_leaves);
    print_balance("  balance (work list)", work, metree::balance::balance);
    print_balance("  balance_reference", reference, balance_reference);
    std::printf("  the same forest: %s\n", verdict(work.nodes() == reference.nodes()));
    print_balance("  balance_synchronous", synchronous, synchronous_on_one_thread);
    print_balance("  balance_synchronous_reference", synchronous_reference, balance_synchronous_reference);
    std::printf("  the same forest: %s\n", verdict(synchronous.nodes() == synchronous_reference.nodes()));
  }

  if (options.anisotropic) {
    std::printf("\n== anisotropic\n  ");
    report_anisotropic_case(Forest({{Element{Element_type::brick, 0,
                                             Lattice_box{{{0, 0, 0}}, {{root_side, root_side, root_side}}}},
                                     0}}));
  }
  std::printf("\npeak RSS of the whole run %.1f MB\n", peak_megabytes());
  return finish();
}

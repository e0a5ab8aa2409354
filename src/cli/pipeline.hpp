#pragma once
// The whole pipeline from a device file to the final mesh (Algorithm 1 up to the tessellation), shared by
// the commands that need a mesh: `refine` prints its counts, `mesh` writes it, `solve` solves on it.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "metree/balance.hpp"
#include "metree/check.hpp"
#include "metree/forest.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/tessellate.hpp"

namespace metree::cli {

/// Seconds since construction or the last lap.
/// " (1.23 s)": a stage's elapsed time on the progress lines (stderr only: no output file holds it).
std::string elapsed(double seconds);

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// Seconds per stage, for the reports (never asserted by a test).
struct Stage_seconds {
  double read = 0, fit = 0, refine = 0, balance = 0, smoothing = 0, tessellate = 0;
};

struct Pipeline_result {
  Pipeline_result(Device d, Refinement_and_doping i, Macro_grid g)
      : device(std::move(d)), inputs(std::move(i)), grid(std::move(g)) {}

  Device device;
  Refinement_and_doping inputs;  // the file's [refinement] with the command line's overrides, and its doping
  Macro_grid grid;
  std::vector<std::string> region_names;
  Refine_statistics refined;
  std::size_t leaves_after_refinement = 0;
  Balance_statistics balanced;
  Smoothing_statistics smoothed;  // empty with --no-smoothing
  Forest_counts counts;           // the forest at the end (after smoothing unless --no-smoothing)
  std::optional<Mesh> mesh;       // absent with --no-smoothing
  Tessellation_counts cells;
  std::size_t templates = 0;      // distinct leaf templates (Tessellation_cache misses)
  double leaves_per_second = 0;
  Stage_seconds seconds;

  /// The volumes the mesh must have: per region and in total, from the macro-elements (exact).
  check::Conformity_options expected_volumes() const;
};

/// Reads, fits, refines, balances and - unless overrides.no_smoothing - makes every leaf splittable and
/// assembles the mesh. Progress goes to stderr when `progress` is set. Throws what the stages throw
/// (Input_error, Limit_error, Internal_error) and Usage_error for bad override values.
Pipeline_result run_pipeline(const Device_options& options, const Refinement_overrides& overrides, bool progress);

/// The exact global checkers on `mesh` (check::check_mesh against p's expected volumes) when --check is
/// given, or neither --check nor --no-check and the mesh has fewer than 10^5 points; nothing otherwise.
std::optional<check::Check_report> run_checks(const Mesh& mesh, const Pipeline_result& p, const Refinement_overrides& overrides,
                                              bool progress);

/// "admissible (conformity ok, Delaunay ok, Theorem 4 ok, Voronoi vertices ok)", or "NOT admissible (...)"
/// with the violation counts.
std::string verdict_text(const check::Check_report& report);

/// Lists the first violations on stderr and throws Internal_error (exit 6) when the report is not
/// admissible: metree's own mesh failed its checkers, a bug or an erratum of the paper.
void require_admissible(const Mesh& mesh, const check::Check_report& report);

}  // namespace metree::cli

#pragma once
// The pipeline (docs/pipeline.md): Algorithm 1 of the paper as one library call, above every stage.
//
//   read_pipeline_input   the device file, read once (its bytes give summary.json's SHA-256)
//   run_pipeline          fit (Section 4.2), refine (4.3), balance (Algorithm 2), make every leaf
//                         splittable (Algorithm 3), tessellate, check (Definitions 3, 4, 6), box data
//                         (Section 4.5) and the per-point fields
//   mesh_forest           the same from a refined forest on: for tests and fuzzers that build forests
//   mesh_files            the files of `metree mesh`: MSH, VTU, the CSVs and summary.json
//   check_mesh_file       `metree check`: any mesh file, with its box-data CSVs, judged exactly
//   solve_contacts        `metree solve`: the box-method Laplace solve with the device's contacts
//
// Every choice is a typed value with its default here or at the stage that owns it; nothing prints.
// Errors are the stages' exceptions (Input_error, Limit_error, Io_error, Internal_error).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "metree/balance.hpp"
#include "metree/check.hpp"
#include "metree/check/findings.hpp"
#include "metree/forest.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/poly_reader.hpp"
#include "metree/geometry/refinement_input.hpp"
#include "metree/io.hpp"
#include "metree/kernel/box_data.hpp"
#include "metree/kernel/mesh.hpp"
#include "metree/solve.hpp"
#include "metree/tessellate.hpp"

namespace metree::pipeline {

// --- Input -----------------------------------------------------------------------------------------

/// A device file read once: its bytes, its device and what it says about refinement and doping.
struct Pipeline_input {
  std::string file;   ///< the path as given: names the input in messages; field CSVs are relative to its directory
  std::string bytes;  ///< the file's contents
  geometry::Device device;
  geometry::Refinement_and_doping refinement;  ///< the file's [refinement] and [[doping]] (empty for .poly)
  double seconds = 0;  ///< spent reading and parsing
};

/// Reads and parses a device file (.toml, or TetGen .poly read with `poly`).
/// \throws Device_error (E0110) when it cannot be read or has another extension, and everything the
///         readers throw (every problem of the file at once).
Pipeline_input read_pipeline_input(const std::string& path, const geometry::Poly_options& poly = {});
/// The same for bytes already in memory; `file` names them (its extension picks the reader).
Pipeline_input parse_pipeline_input(std::string file, std::string bytes, const geometry::Poly_options& poly = {});

/// The SHA-256 of the input's bytes, as 64 lower-case hexadecimal digits (summary.json).
std::string sha256_hex(std::string_view bytes);

// --- Options ---------------------------------------------------------------------------------------

/// Which implementation of Algorithm 2 balances the forest (docs/balance.md).
enum class Balance_variant {
  synchronous,  ///< order-independent (balance::balance_synchronous): the default
  algorithm_2,  ///< Algorithm 2 as printed, with a work list (balance::balance)
};
/// "synchronous", "algorithm2": the names of the command line's --balance and of summary.json.
const char* to_string(Balance_variant variant);
std::optional<Balance_variant> balance_variant_from_string(std::string_view name);

/// When the exact global checkers judge the final mesh.
enum class Check_policy {
  automatic,  ///< when the mesh has fewer than automatic_check_max_points points
  always,
  never,
};
/// Far above what the mesher makes in an hour: the check is then a small share of a run (docs/performance.md).
inline constexpr std::size_t automatic_check_max_points = 10'000'000;

/// The file's [refinement] values that the command line may override (each absent: the file's).
struct Refinement_overrides {
  std::optional<geometry::Axis_lengths> max_size, min_size;
  std::optional<int> max_depth;
  std::optional<std::uint64_t> max_points;
  std::optional<Rational> max_asinh_difference;
};

/// The exact positive number of an option from its text ("0.5", "1/3"): the command line's and the
/// Python module's --max-size, --min-size and --max-asinh-difference.
/// \throws Input_error "OPTION: ..." saying what is wrong with the text, or "OPTION must be positive, not 'TEXT'".
Rational parse_positive(std::string_view text, const std::string& option);
/// One length for all three axes, or three (hx, hy, hz), each with parse_positive.
/// \throws Input_error as parse_positive, and "OPTION takes one length or three (hx,hy,hz), not N".
geometry::Axis_lengths parse_axis_lengths(const std::vector<std::string>& texts, const std::string& option);

/// The limits of the forest: the deepest refinement per axis and the most points.
struct Forest_limits {
  int max_depth = default_max_depth;
  std::uint64_t max_points = forest::default_max_points;
};

/// How the pipeline runs from the forest on (run_pipeline and mesh_forest).
struct Mesh_options {
  Balance_variant balance = Balance_variant::synchronous;
  /// false: stop after balance (no Algorithm 3, no mesh, no checks), for devices whose smoothing is too long.
  bool smoothing = true;
  std::size_t max_smoothing_loops = tessellate::default_max_smoothing_loops;
  /// Cut every pyramid, prism and hexahedron into tetrahedra (tessellate::cut_into_tetrahedra).
  bool tets_only = false;
  Check_policy check = Check_policy::automatic;
  /// Threads of the stages that work in parallel (Algorithm 3's per-leaf work, the checkers); 0: one
  /// per core. Nothing the pipeline returns or writes depends on it.
  unsigned threads = 0;
  /// A checked mesh that is not admissible is metree's own bug: Internal_error (require_admissible).
  /// false: the report is returned as it is, for a caller that prints it first.
  bool require_admissible = true;
  /// The voronoi stage (box data) and, in run_pipeline, the per-point fields.
  bool box_data = true;
};

/// The stages, in order, as Progress names them.
enum class Stage { read, fit, refine, balance, smoothing, tessellate, tets_only, check, voronoi, fields };
const char* to_string(Stage stage);

/// Progress for a terminal; both may be empty. The lines have no trailing newline.
struct Progress {
  /// While refinement or Algorithm 3 runs: a line that replaces the previous one.
  std::function<void(const std::string& line)> update;
  /// When a stage ends: a line with its counts ("fit: 12 macro-elements") and its seconds.
  std::function<void(Stage stage, const std::string& line, double seconds)> done;
};

struct Pipeline_options {
  geometry::Tensor_grid_options grid;  ///< the tensor grid of the fit (and of a .poly file's reader)
  Refinement_overrides refinement;
  /// Split every element across all three axes: the modified octree Omega_oct of Table 1.
  bool isotropic = false;
  Mesh_options mesh;
  Progress progress;
};

// --- Results ---------------------------------------------------------------------------------------

/// Seconds per stage, for the reports (never asserted by a test).
/// The process's peak resident bytes at the end of each stage: a high-water mark, so each is at least the
/// one of the stage before; 0 for a stage that did not run (or where the system does not say).
struct Stage_peak_bytes {
  std::uint64_t read = 0, fit = 0, refine = 0, balance = 0, smoothing = 0, tessellate = 0, tets_only = 0, check = 0,
                voronoi = 0, fields = 0;
};

struct Stage_seconds {
  double read = 0, fit = 0, refine = 0, balance = 0, smoothing = 0, tessellate = 0, tets_only = 0, check = 0,
         voronoi = 0, fields = 0;
  Stage_peak_bytes peak_bytes;
};

/// What mesh_forest makes of a forest: the forest at the end and everything after refinement.
struct Mesh_result {
  explicit Mesh_result(forest::Forest f) : forest(std::move(f)) {}

  forest::Forest forest;  ///< balanced and, unless smoothing is off, smoothed
  balance::Balance_statistics balanced;
  tessellate::Smoothing_statistics smoothed;  ///< empty without smoothing
  forest::Forest_counts counts;               ///< of the forest at the end
  /// The final mesh (after tets_only when asked); absent without smoothing.
  std::optional<Mesh> mesh;
  tessellate::Tessellation_counts cells;  ///< of the tessellation, before tets_only
  /// The leaf templates the tessellation used (its misses are the distinct templates).
  tessellate::Tessellation_cache templates;
  double leaves_per_second = 0;  ///< leaf decisions of Algorithm 3 and the tessellation, per second
  std::optional<check::Check_report> report;  ///< when the check policy ran the checkers
  std::optional<Box_data> box_data;           ///< when Mesh_options::box_data
  Stage_seconds seconds;
};

/// A named array of values per mesh point (net_doping, box_volume).
using Point_field = io::Point_data;

/// Everything run_pipeline computed.
struct Pipeline_result {
  Pipeline_input input;  ///< with the overrides applied to input.refinement.refinement
  Pipeline_options options;  ///< as run (without the progress callbacks)
  geometry::Macro_grid grid;
  std::vector<std::string> region_names;  ///< the device's regions, in order
  forest::Refine_statistics refined;
  std::size_t leaves_after_refinement = 0;
  Mesh_result meshed;
  /// With box data: box_volume (each point's whole Voronoi box) and, when the device has doping,
  /// net_doping (in the lowest-numbered doped region at the point).
  std::vector<Point_field> point_fields;
  Stage_seconds seconds;  ///< every stage's, meshed.seconds' included
};

// --- Running ---------------------------------------------------------------------------------------

/// Fits, refines, balances and - as options.mesh says - makes every leaf splittable, tessellates,
/// checks and assembles the box data and the per-point fields.
/// \throws what the stages throw; Internal_error when the checked mesh is not admissible (unless
///         options.mesh.require_admissible is false).
Pipeline_result run_pipeline(Pipeline_input input, const Pipeline_options& options);

/// The pipeline after refinement, on any refined forest over `frame` whose roots share whole faces:
/// balance, Algorithm 3 within `limits` and options.max_smoothing_loops, the mesh with `region_names`,
/// the checks against the roots' exact volumes, the box data.
Mesh_result mesh_forest(forest::Forest forest, const Lattice_frame& frame, std::vector<std::string> region_names,
                        const Forest_limits& limits, const Mesh_options& options, const Progress& progress = {});

/// The exact volumes a mesh of the forest must have: each region's and the whole domain's, from the
/// roots (the macro-elements).
check::Conformity_options expected_volumes(const forest::Forest& forest, const Lattice_frame& frame);

/// Throws Internal_error, listing the first violations, when the report is not admissible: metree's own
/// mesh failed its checkers (a bug, or an erratum of the paper).
void require_admissible(const Mesh& mesh, const check::Check_report& report);

/// "admissible (conformity ok, Delaunay ok, Theorem 4 ok, Voronoi vertices ok)", or "NOT admissible
/// (...)" with the violation counts.
std::string verdict_text(const check::Check_report& report);

// --- The files of `metree mesh` (docs/formats.md) --------------------------------------------------

struct Mesh_file_options {
  io::Msh_version msh_version = io::Msh_version::v4_1;
};

/// mesh.msh, mesh.vtu, points.csv, edges.csv, volumes.csv and summary.json, by name: byte-identical from
/// run to run for the same input and options (no time or memory figure is in them; run_json has those).
/// \pre the result has a mesh and box data (Mesh_options::smoothing and box_data).
std::map<std::string, std::string> mesh_files(const Pipeline_result& result, const Mesh_file_options& options = {});

/// What differs from run to run, as the JSON object `"run"` of `metree mesh --json`: seconds per stage
/// (with `files_seconds` for making the files) and peak memory (docs/formats.md). Never written to a file.
std::string run_json(const Pipeline_result& result, double files_seconds);

// --- `metree check` on any mesh file --------------------------------------------------------------

struct Check_file_options {
  std::string mesh;  ///< .msh, .vtu, .node or .ele (io::read_mesh_file)
  /// Sphere violations of relative size at most this are decimal round-off, not violations.
  std::optional<Rational> tolerance;
  std::optional<std::string> edges, volumes;  ///< edges.csv and volumes.csv to judge with the mesh
  unsigned threads = 0;  ///< of the checkers (0: one per core); the report does not depend on it
  /// The all-rational reference checkers (check/reference.hpp) instead of the fast ones: the same report,
  /// slowly, for a second opinion.
  bool reference = false;
};

struct Check_file_result {
  Mesh mesh;
  check::Check_report report;
  check::Findings findings;
};

/// Reads the mesh and its box-data files, runs every checker and classifies what they found.
Check_file_result check_mesh_file(const Check_file_options& options);
/// The same on a mesh already in memory (the Python module's metree.check): everything of
/// check_mesh_file but reading options.mesh; the box-data files are read as there.
Check_file_result check_mesh_data(Mesh mesh, const Check_file_options& options);

/// The findings of one region (none: of the whole mesh) by (round-off, kind), real ones first: the order
/// in which `metree check` prints them, as text and as JSON.
using Finding_groups = std::map<std::pair<bool, std::string>, std::vector<const check::Finding*>>;
Finding_groups group_findings(const std::vector<check::Finding>& findings, std::optional<std::uint32_t> region);
/// `metree check` lists this many findings of each group; the count says how many there are.
inline constexpr std::size_t listed_findings_per_group = 20;

/// `metree check --json`: the result as one JSON object (indented by 2, no final newline) whose "mesh" is
/// `mesh_name`. The command line and the Python module's Report.to_json() print this text.
std::string check_json(const std::string& mesh_name, const Check_file_result& result);

// --- `metree solve` -------------------------------------------------------------------------------

/// The Laplace solve on the box-method matrix of the result's mesh with the device's contacts, each at
/// the voltage `voltages` gives it (0 for the others).
/// \throws Input_error (E1206) naming the device file when `voltages` names a contact the device lacks
///         (check_contact_names does that before any work), and what solve::solve_contacts throws.
/// \pre the result has a mesh and box data.
solve::Solution solve_contacts(const Pipeline_result& result, const std::map<std::string, double>& voltages,
                               std::size_t max_unknowns = solve::Solve_options{}.max_unknowns);
void check_contact_names(const Pipeline_input& input, const std::map<std::string, double>& voltages);

}  // namespace metree::pipeline

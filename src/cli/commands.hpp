#pragma once
// The subcommands of the metree command line (main.cpp parses, these run). Every command only turns its
// options into the library's typed values, calls the library (metree/pipeline.hpp) and formats what it
// returns; the defaults are the library's.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metree/generate.hpp"
#include "metree/pipeline.hpp"

namespace metree::cli {

/// Options shared by the commands that read a device.
struct Device_options {
  std::string file;
  geometry::Tensor_grid_options grid;
};

/// The options of the commands that run the pipeline (refine, mesh, solve), as the command line gives
/// them; to_pipeline_options makes the library's typed values of them.
struct Pipeline_command_options {
  Device_options device;
  std::optional<std::string> max_size, min_size;  // "h" or "hx,hy,hz", exact
  std::optional<int> max_depth;
  std::optional<std::uint64_t> max_points;
  std::optional<std::string> max_asinh_difference;  // exact
  bool isotropic = false;
  pipeline::Balance_variant balance = pipeline::Balance_variant::synchronous;
  std::size_t max_smoothing_loops = tessellate::default_max_smoothing_loops;
  bool check = false, no_check = false;  // --check, --no-check; neither: pipeline::Check_policy::automatic
  bool no_smoothing = false;             // refine --no-smoothing
  unsigned threads = 0;                  // of the checkers; 0: one per core
  bool quiet = false;
  bool json = false;
};

/// The library's options for these command-line options, with progress on stderr when it is a terminal
/// and --quiet is not given. \throws Usage_error for a length or number that is not exact and positive.
pipeline::Pipeline_options to_pipeline_options(const Pipeline_command_options& options);

/// `metree check MESH`: what the options set (docs/cli.md).
struct Check_options {
  std::string mesh;
  std::optional<std::string> tolerance;       // exact decimal or p/q
  std::optional<std::string> edges, volumes;  // the box-method CSVs
  unsigned threads = 0;                       // 0: one per core
  bool reference = false;                     // the all-rational reference checkers
  bool json = false;
  bool quiet = false;
};

/// `metree mesh FILE`: what its own options set (docs/cli.md).
struct Mesh_options {
  std::optional<std::string> output;  // -o DIR; default: the file's stem + ".metree" in the current directory
  io::Msh_version msh_version = pipeline::Mesh_file_options{}.msh_version;
  bool tets_only = false;
};

/// `metree solve FILE`: what its own options set (docs/cli.md).
struct Solve_command_options {
  std::vector<std::string> contacts;  // NAME=V, V an exact decimal or p/q (volts)
  std::optional<std::string> output;  // i,potential CSV
  std::size_t max_unknowns = solve::Solve_options{}.max_unknowns;
};

/// `metree generate`: what its options set (docs/cli.md, docs/generate.md).
struct Generate_command_options {
  std::string seed;  // a decimal integer from 0 to 2^64 - 1
  int regions = 3;
  std::optional<std::string> features;  // comma-separated; default every feature
  std::string format = "toml";          // toml, poly or geo
  std::optional<std::string> output;    // -o FILE, written atomically; default stdout
  std::optional<std::string> invalid;   // --invalid CLASS: one fault of that class (docs/generate.md)
};

/// `metree shrink FILE --until COMMAND`: what its options set (docs/cli.md, docs/generate.md).
struct Shrink_command_options {
  std::string file;                   // the device, .toml
  std::string until;                  // a shell command; {} is the candidate's path (appended without it)
  std::string format = "toml";        // what COMMAND is given and the result is written as: toml, poly, geo
  std::optional<std::string> output;  // -o FILE; default FILE's stem + ".shrunk." + format
  std::optional<std::string> invalid;  // --invalid CLASS: COMMAND gets each candidate with this fault
  std::string invalid_seed = "0";       // --invalid-seed N: the seed that chooses the faulty region
  bool quiet = false;
};

/// `metree explain leaf`: the leaf named by its type, its key's half-extents and its key string (docs/cli.md).
struct Explain_leaf_options {
  std::string type;          // brick, prism or pyramid
  std::string half_extents;  // "hx,hy,hz": coprime positive integers, position (i, j, k) at (i hx, j hy, k hz)
  std::string key;           // 27 characters, '#' at position i + 3j + 9k where S has a point, else '.'
};

/// The leaf's tessellation before and after Algorithm 3's insertion, as JSON on stdout.
/// \throws Input_error (exit 3) for an unknown type, half-extents that are not coprime positive
///         integers, or a key that is not 27 characters of '#' and '.' or not a leaf of that type.
int run_explain_leaf(const Explain_leaf_options& options);
int run_fit(const Device_options& device, int max_depth);
/// \throws Input_error (exit 3) when COMMAND does not fail on FILE itself.
int run_shrink(const Shrink_command_options& options);
/// The decimal digits of a seed as a 64-bit integer: no sign, no other character, no wrap-around.
/// \throws Usage_error naming `option` otherwise.
std::uint64_t parse_seed(const std::string& text, const std::string& option);
/// The fault class `name` for files of `format`. \throws Input_error for an unknown class, Usage_error
/// for flipped-face in a format whose faces have no orientation (poly, geo).
generate::Invalid_class parse_fault(const std::string& name, const std::string& format);
/// \throws Usage_error for a seed that is no integer from 0 to 2^64 - 1, an unknown or empty feature list.
int run_generate(const Generate_command_options& options);
int run_refine(const Pipeline_command_options& options);
/// Writes the mesh directory; a mesh that fails the checkers is an Internal_error and nothing is written.
int run_mesh(const Pipeline_command_options& options, const Mesh_options& mesh_options);
/// Exit 0 when the mesh is admissible, 1 when not (docs/cli.md).
int run_check(const Check_options& options);
int run_solve(const Pipeline_command_options& options, const Solve_command_options& solve_options);

/// " (1.23 s)": a stage's elapsed time on the progress lines (stderr only: no output file holds it).
std::string elapsed(double seconds);

}  // namespace metree::cli

#pragma once
// The subcommands of the metree command line (main.cpp parses, these run).
#include <optional>
#include <string>
#include <vector>

#include "metree/geometry/fit.hpp"
#include "metree/geometry/refinement_input.hpp"

namespace metree::cli {

/// Options shared by the commands that read a device.
struct Device_options {
  std::string file;
  Tensor_grid_options grid;
};

/// What the refinement options of the command line set; each overrides the file's [refinement].
struct Refinement_overrides {
  std::optional<std::string> max_size, min_size;  // "h" or "hx,hy,hz", exact
  std::optional<int> max_depth;
  std::optional<std::uint64_t> max_points;
  std::optional<std::string> max_asinh_difference;
  bool isotropic = false;
  std::string balance = "synchronous";  // or "algorithm2"
  std::size_t max_smoothing_loops = 200;
  /// Run the global checkers on the final mesh (--check, --no-check); neither: when it has fewer than
  /// 10^5 points.
  bool check = false, no_check = false;
  /// Stop after Algorithm 2 (refinement and balance only): for devices whose smoothing is too long.
  bool no_smoothing = false;
};

struct Output_options {
  bool quiet = false;
  bool json = false;
};

/// `metree check MESH`: what the options set (docs/cli.md).
struct Check_options {
  std::string mesh;
  std::optional<std::string> tolerance;  // exact decimal or p/q
  std::optional<std::string> edges, volumes;  // the box-method CSVs of issue 6
  bool json = false;
  bool quiet = false;
};

/// `metree mesh FILE`: what its own options set (docs/cli.md).
struct Mesh_options {
  std::optional<std::string> output;  // -o DIR; default: the file's stem + ".metree" in the current directory
  std::string msh_version = "4.1";    // or "2.2"
  bool tets_only = false;
};

/// `metree solve FILE`: what its own options set (docs/cli.md).
struct Solve_command_options {
  std::vector<std::string> contacts;  // NAME=V, V an exact decimal or p/q (volts)
  std::optional<std::string> output;  // i,potential CSV
  std::size_t max_unknowns = 1'000'000;
  bool json = false;
  bool quiet = false;
};

int run_fit(const Device_options& device, int max_depth);
int run_refine(const Device_options& device, const Refinement_overrides& overrides, const Output_options& output);
/// Writes the mesh directory; a mesh that fails the checkers is an Internal_error and nothing is written.
int run_mesh(const Device_options& device, const Refinement_overrides& overrides, const Output_options& output,
             const Mesh_options& options);
/// Exit 0 when the mesh is admissible, 1 when not (docs/cli.md).
int run_check(const Check_options& options);
int run_solve(const Device_options& device, const Refinement_overrides& overrides, const Solve_command_options& options);

}  // namespace metree::cli

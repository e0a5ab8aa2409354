// The metree command line. Exit statuses (docs/cli.md): 0 success, 1 `check` found the mesh not
// admissible, 2 usage error, 3 invalid input, 4 a limit was reached, 5 an I/O error, 6 an internal error.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "metree/element.hpp"
#include "metree/geometry/cut_patterns.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/version.hpp"
#include "usage_error.hpp"

namespace {

constexpr int exit_usage = 2;
constexpr int exit_invalid_input = 3;
constexpr int exit_limit = 4;
constexpr int exit_io = 5;
constexpr int exit_internal = 6;

void add_device_options(CLI::App& command, metree::cli::Device_options& options) {
  command.add_option("FILE", options.file, "the device file (.toml)")->required();
  command.add_option("--max-grid-lines", options.grid.max_lines_per_axis,
                     "the most tensor-grid lines per axis before the closure is declared not to terminate")
      ->capture_default_str();
}


/// The refinement and smoothing options shared by every command that runs the pipeline (docs/cli.md).
void add_refinement_options(CLI::App& command, metree::cli::Refinement_overrides& overrides) {
  command.add_option("--max-size", overrides.max_size, "split while longer than this: h or hx,hy,hz (micrometres, exact)");
  command.add_option("--min-size", overrides.min_size, "never split into halves shorter than this: h or hx,hy,hz");
  command.add_option("--max-depth", overrides.max_depth, "the most levels below a macro-element along an axis (default 20)")
      ->check(CLI::Range(0, metree::max_supported_depth - 2));
  command.add_option("--max-points", overrides.max_points, "the most points of the forest (default 50000000)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4'000'000'000}));
  command.add_option("--max-asinh-difference", overrides.max_asinh_difference,
                     "the doping criterion's limit on |asinh(N(p)/2n_i) - asinh(N(q)/2n_i)| along an edge");
  command.add_flag("--isotropic", overrides.isotropic, "split every element across all three axes (Omega_oct)");
  command.add_option("--balance", overrides.balance,
                     "synchronous (order-independent, the default) or algorithm2 (Algorithm 2 as printed, with a work list)")
      ->check(CLI::IsMember({"synchronous", "algorithm2"}))
      ->capture_default_str();
  command.add_option("--max-smoothing-loops", overrides.max_smoothing_loops,
                     "the most passes of Algorithm 3 (make irregular leaves splittable)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000}));
}

/// What every command that runs the pipeline (refine, mesh) reads from its command line.
struct Pipeline_options {
  metree::cli::Device_options device;
  metree::cli::Refinement_overrides overrides;
  metree::cli::Output_options output;
};

/// The device, refinement, checker and output options shared by those commands (docs/cli.md).
void add_pipeline_options(CLI::App& command, Pipeline_options& options) {
  add_device_options(command, options.device);
  add_refinement_options(command, options.overrides);
  command.add_flag("--check", options.overrides.check,
                   "run the exact global checkers on the mesh (the default when it has fewer than 100000 points)");
  command.add_flag("--no-check", options.overrides.no_check, "do not run the global checkers")->excludes("--check");
  command.add_flag("--quiet,-q", options.output.quiet, "no progress on the terminal");
  command.add_flag("--json", options.output.json, "print the summary as JSON");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace metree::cli;
  CLI::App app{"metree: exact mixed element tree meshes for the box method"};
  app.set_version_flag("--version,-V", std::string("metree ") + metree::version_string);
  app.require_subcommand(1);

  auto* explain = app.add_subcommand("explain", "print one of the tables metree is built on");
  std::string topic;
  explain->add_option("topic", topic, "refinement (the split table of Section 3.3) or patterns (the cut patterns of Fig. 13)")
      ->required()
      ->check(CLI::IsMember({"refinement", "patterns"}));

  auto* fit = app.add_subcommand("fit", "read a device, check it and fit it with macro-elements (Section 4.2)");
  Device_options fit_device;
  int fit_depth = metree::default_max_depth;
  add_device_options(*fit, fit_device);
  fit->add_option("--max-depth", fit_depth, "the lattice resolution: the deepest refinement allowed")
      ->capture_default_str()
      ->check(CLI::Range(0, metree::max_supported_depth));

  auto* refine = app.add_subcommand("refine", "fit, refine by the criteria (Section 4.3) and balance (Algorithm 2)");
  Pipeline_options refine_options;
  add_pipeline_options(*refine, refine_options);
  refine->add_flag("--no-smoothing", refine_options.overrides.no_smoothing,
                   "stop after balance (Algorithm 2): no Algorithm 3, no tessellation, no checks");

  auto* mesh = app.add_subcommand("mesh", "the whole pipeline, checked, written into DIR: mesh.msh, mesh.vtu, CSVs, summary.json");
  Pipeline_options mesh_pipeline;
  Mesh_options mesh_options;
  add_pipeline_options(*mesh, mesh_pipeline);
  mesh->add_option("-o,--output", mesh_options.output, "the output directory (default: the file's stem + .metree, here)");
  mesh->add_option("--msh-version", mesh_options.msh_version, "the MSH version of mesh.msh: 4.1 or 2.2")
      ->check(CLI::IsMember({"4.1", "2.2"}))
      ->capture_default_str();
  mesh->add_flag("--tets-only", mesh_options.tets_only,
                 "cut every pyramid, prism and hexahedron into tetrahedra (each quadrilateral by its diagonal through its smallest-numbered vertex)");

  auto* check = app.add_subcommand("check", "judge any mesh (.msh, .vtu, .node/.ele) exactly: conformity, Delaunay, Theorem 4, Voronoi");
  Check_options check_options;
  check->add_option("MESH", check_options.mesh, "the mesh file; a points.csv beside it gives the exact coordinates")->required();
  check->add_option("--tolerance", check_options.tolerance,
                    "sphere violations of relative size at most this (exact decimal or p/q) are round-off, not violations");
  check->add_option("--edges", check_options.edges, "edges.csv (i,j,region,coupling,coupling_exact): report negative couplings");
  check->add_option("--volumes", check_options.volumes, "volumes.csv (i,region,volume,volume_exact): box volumes per region against the cells'");
  check->add_flag("--json", check_options.json, "print the report as JSON");
  check->add_flag("--quiet,-q", check_options.quiet, "print only the verdict");

  auto* solve = app.add_subcommand("solve", "solve the Laplace equation with Dirichlet contacts on the box-method matrix (docs/solve.md)");
  Device_options solve_device;
  Refinement_overrides solve_overrides;
  Solve_command_options solve_options;
  add_device_options(*solve, solve_device);
  add_refinement_options(*solve, solve_overrides);
  solve->add_option("--contact", solve_options.contacts, "NAME=V: contact NAME at V volts (exact decimal or p/q), once per contact; others at 0")
      ->allow_extra_args(false);
  solve->add_option("-o,--output", solve_options.output, "write the potentials as i,potential CSV (atomically)");
  solve->add_option("--max-unknowns", solve_options.max_unknowns, "the most free points the direct solver takes")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100'000'000}));
  solve->add_flag("--json", solve_options.json, "print the result as JSON");
  solve->add_flag("--quiet,-q", solve_options.quiet, "no progress on the terminal");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : exit_usage;
  }

  try {
    if (*explain) {
      std::cout << (topic == "refinement" ? metree::explain_refinement() : metree::explain_cut_patterns());
      return 0;
    }
    if (*fit) return run_fit(fit_device, fit_depth);
    if (*refine) return run_refine(refine_options.device, refine_options.overrides, refine_options.output);
    if (*mesh) return run_mesh(mesh_pipeline.device, mesh_pipeline.overrides, mesh_pipeline.output, mesh_options);
    if (*check) return run_check(check_options);
    if (*solve) return run_solve(solve_device, solve_overrides, solve_options);
  } catch (const Usage_error& e) {
    std::cerr << "metree: " << e.what() << "\n";
    return exit_usage;
  } catch (const metree::Input_error& e) {
    std::cerr << e.what() << "\n";
    return exit_invalid_input;
  } catch (const metree::Io_error& e) {
    std::cerr << "metree: " << e.what() << "\n";
    return exit_io;
  } catch (const metree::Limit_error& e) {
    std::cerr << "metree: limit reached: " << e.what() << "\n";
    return exit_limit;
  } catch (const std::exception& e) {
    std::cerr << "metree: internal error: " << e.what() << "\n";
    return exit_internal;
  }
  return exit_usage;
}

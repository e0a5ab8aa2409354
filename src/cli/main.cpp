// The metree command line. Exit statuses (docs/cli.md): 0 success, 1 `check` found the mesh not
// admissible, 2 usage error, 3 invalid input, 4 a limit was reached, 5 an I/O error, 6 an internal error.
#include <CLI/CLI.hpp>
#include <gmp.h>

#include <csignal>
#include <cstdlib>

#include <exception>
#include <map>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "huge_pages.hpp"
#include "metree/element.hpp"
#include "metree/generate.hpp"
#include "metree/geometry/cut_patterns.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/version.hpp"
#include "usage_error.hpp"

namespace {

// GMP aborts when an allocation fails; these throw std::bad_alloc instead, so that running out of
// memory is a limit like any other (exit 4). GMP's state after the throw is undefined, which is harmless
// here: the command stops, and its outputs are written only after all work is done.
void* gmp_allocate(std::size_t size) {
  void* memory = std::malloc(size);
  if (memory == nullptr) throw std::bad_alloc();
  return memory;
}
void* gmp_reallocate(void* old, std::size_t /*old_size*/, std::size_t size) {
  void* memory = std::realloc(old, size);
  if (memory == nullptr) throw std::bad_alloc();
  return memory;
}
void gmp_free(void* memory, std::size_t /*size*/) { std::free(memory); }

/// Failures of the machine become exceptions with a message rather than the end of the process: GMP's
/// allocations throw, and a file-size limit (ulimit -f) makes write fail with EFBIG instead of raising
/// SIGXFSZ, which would kill the process half way through a temporary file.
void report_resource_failures_as_errors() {
  mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free);
  std::signal(SIGXFSZ, SIG_IGN);
}

constexpr int exit_usage = 2;
constexpr int exit_invalid_input = 3;
constexpr int exit_limit = 4;
constexpr int exit_io = 5;
constexpr int exit_internal = 6;

/// An option that takes one of the names of `choices` and sets `value` to its value; any other text is
/// a usage error that lists the names.
template <class Value>
CLI::Option* add_choice(CLI::App& command, const std::string& name, Value& value, const std::map<std::string, Value>& choices,
                        const std::string& help) {
  std::vector<std::string> names;
  for (const auto& [choice, unused] : choices) names.push_back(choice);
  return command.add_option_function<std::string>(name, [&value, choices](const std::string& text) { value = choices.at(text); }, help)
      ->check(CLI::IsMember(names));
}

void add_device_options(CLI::App& command, metree::cli::Device_options& options) {
  command.add_option("FILE", options.file, "the device file (.toml or TetGen .poly)")->required();
  command.add_option("--max-grid-lines", options.grid.max_lines_per_axis,
                     "the most tensor-grid lines per axis before the closure is declared not to terminate")
      ->capture_default_str();
  command.add_option("--max-grid-passes", options.grid.max_passes,
                     "the most passes of the tensor-grid closure before it is declared not to terminate")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

/// The refinement and smoothing options shared by every command that runs the pipeline (docs/cli.md).
void add_refinement_options(CLI::App& command, metree::cli::Pipeline_command_options& options) {
  using metree::pipeline::Balance_variant;
  add_device_options(command, options.device);
  command.add_option("--max-size", options.max_size, "split while longer than this: h or hx,hy,hz (micrometres, exact)");
  command.add_option("--min-size", options.min_size, "never split into halves shorter than this: h or hx,hy,hz");
  command.add_option("--max-depth", options.max_depth,
                     "the most levels below a macro-element along an axis (default " + std::to_string(metree::default_max_depth) + ")")
      ->check(CLI::Range(0, metree::max_supported_depth - 2));
  command.add_option("--max-points", options.max_points,
                     "the most points of the forest (default " + std::to_string(metree::forest::default_max_points) + ")")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4'000'000'000}));
  command.add_option("--max-asinh-difference", options.max_asinh_difference,
                     "the doping criterion's limit on |asinh(N(p)/2n_i) - asinh(N(q)/2n_i)| along an edge");
  command.add_flag("--isotropic", options.isotropic, "split every element across all three axes (Omega_oct)");
  const std::map<std::string, Balance_variant> variants{
      {metree::pipeline::to_string(Balance_variant::synchronous), Balance_variant::synchronous},
      {metree::pipeline::to_string(Balance_variant::algorithm_2), Balance_variant::algorithm_2}};
  add_choice(command, "--balance", options.balance, variants,
             "synchronous (order-independent, the default) or algorithm2 (Algorithm 2 as printed, with a work list)")
      ->default_str(metree::pipeline::to_string(options.balance));
  command.add_option("--max-smoothing-loops", options.max_smoothing_loops,
                     "the most passes of Algorithm 3 (make irregular leaves splittable)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000}));
}

/// The device, refinement, checker and output options of refine and mesh (docs/cli.md).
void add_pipeline_options(CLI::App& command, metree::cli::Pipeline_command_options& options) {
  add_refinement_options(command, options);
  command.add_flag("--check", options.check,
                   "run the exact global checkers on the mesh (the default when it has fewer than " +
                       std::to_string(metree::pipeline::automatic_check_max_points) + " points)");
  command.add_flag("--no-check", options.no_check, "do not run the global checkers")->excludes("--check");
  command.add_option("--threads", options.threads, "threads of Algorithm 3's per-leaf work and of the checkers (0: one per core); the output does not depend on it")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  command.add_flag("--quiet,-q", options.quiet, "no progress on the terminal");
  command.add_flag("--json", options.json, "print the summary as JSON");
}

/// Every subcommand and what its options set.
struct Command_line {
  CLI::App* explain = nullptr;
  std::string topic;
  std::optional<std::string> leaf_type, leaf_half_extents, leaf_key;
  CLI::App* fit = nullptr;
  metree::cli::Device_options fit_device;
  int fit_depth = metree::default_max_depth;
  CLI::App* refine = nullptr;
  metree::cli::Pipeline_command_options refine_options;
  CLI::App* mesh = nullptr;
  metree::cli::Pipeline_command_options mesh_pipeline;
  metree::cli::Mesh_options mesh_options;
  CLI::App* check = nullptr;
  metree::cli::Check_options check_options;
  CLI::App* solve = nullptr;
  metree::cli::Pipeline_command_options solve_pipeline;
  metree::cli::Solve_command_options solve_options;
  CLI::App* generate = nullptr;
  metree::cli::Generate_command_options generate_options;
  CLI::App* shrink = nullptr;
  metree::cli::Shrink_command_options shrink_options;
};

void add_explain_and_fit(CLI::App& app, Command_line& c) {
  c.explain = app.add_subcommand("explain", "print one of the tables metree is built on");
  c.explain->add_option("topic", c.topic,
                        "refinement (the split table of Section 3.3), patterns (the cut patterns of Fig. 13) or leaf (one leaf "
                        "before and after Algorithm 3, as JSON)")
      ->required()
      ->check(CLI::IsMember({"refinement", "patterns", "leaf"}));
  // Checked by run_explain_leaf rather than here: a wrong leaf is invalid input (exit 3), like a wrong file.
  c.explain->add_option("--type", c.leaf_type, "explain leaf: brick, prism or pyramid");
  c.explain->add_option("--half-extents", c.leaf_half_extents,
                        "explain leaf: hx,hy,hz, coprime positive integers; position (i, j, k) is at (i hx, j hy, k hz)");
  c.explain->add_option("--key", c.leaf_key, "explain leaf: 27 characters, '#' at position i + 3j + 9k where the leaf has a point, else '.'");
  c.fit = app.add_subcommand("fit", "read a device, check it and fit it with macro-elements (Section 4.2)");
  add_device_options(*c.fit, c.fit_device);
  c.fit->add_option("--max-depth", c.fit_depth, "the lattice resolution: the deepest refinement allowed")
      ->capture_default_str()
      ->check(CLI::Range(0, metree::max_supported_depth));
}

void add_refine_and_mesh(CLI::App& app, Command_line& c) {
  c.refine = app.add_subcommand("refine", "fit, refine by the criteria (Section 4.3) and balance (Algorithm 2)");
  add_pipeline_options(*c.refine, c.refine_options);
  c.refine->add_flag("--no-smoothing", c.refine_options.no_smoothing,
                     "stop after balance (Algorithm 2): no Algorithm 3, no tessellation, no checks");

  using metree::io::Msh_version;
  c.mesh = app.add_subcommand("mesh", "the whole pipeline, checked, written into DIR: mesh.msh, mesh.vtu, CSVs, summary.json");
  add_pipeline_options(*c.mesh, c.mesh_pipeline);
  c.mesh->add_option("-o,--output", c.mesh_options.output, "the output directory (default: the file's stem + .metree, here)");
  const std::map<std::string, Msh_version> msh_versions{{metree::io::to_string(Msh_version::v4_1), Msh_version::v4_1},
                                                        {metree::io::to_string(Msh_version::v2_2), Msh_version::v2_2}};
  add_choice(*c.mesh, "--msh-version", c.mesh_options.msh_version, msh_versions, "the MSH version of mesh.msh: 4.1 or 2.2")
      ->default_str(metree::io::to_string(c.mesh_options.msh_version));
  c.mesh->add_flag("--tets-only", c.mesh_options.tets_only,
                   "cut every pyramid, prism and hexahedron into tetrahedra (each quadrilateral by its diagonal through its smallest-numbered vertex)");
}

void add_check_and_solve(CLI::App& app, Command_line& c) {
  c.check = app.add_subcommand("check", "judge any mesh (.msh, .vtu, .vtk, .mesh, .node/.ele) exactly: conformity, Delaunay, Theorem 4, Voronoi");
  auto& check = c.check_options;
  c.check->add_option("MESH", check.mesh, "the mesh file; a points.csv beside it gives the exact coordinates")->required();
  c.check->add_option("--tolerance", check.tolerance,
                      "sphere violations of relative size at most this (exact decimal or p/q) are round-off, not violations");
  c.check->add_option("--edges", check.edges, "edges.csv (i,j,region,coupling,coupling_exact): report negative couplings");
  c.check->add_option("--volumes", check.volumes, "volumes.csv (i,region,volume,volume_exact): box volumes per region against the cells'");
  c.check->add_option("--threads", check.threads, "threads of the checkers (0: one per core); the report does not depend on it")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  c.check->add_flag("--reference", check.reference,
                    "use the slow all-rational reference checkers instead of the fast ones: the same report, a second opinion");
  c.check->add_flag("--json", check.json, "print the report as JSON");
  c.check->add_flag("--quiet,-q", check.quiet, "print only the verdict");

  c.solve = app.add_subcommand("solve", "solve the Laplace equation with Dirichlet contacts on the box-method matrix (docs/solve.md)");
  add_refinement_options(*c.solve, c.solve_pipeline);
  c.solve->add_option("--contact", c.solve_options.contacts, "NAME=V: contact NAME at V volts (exact decimal or p/q), once per contact; others at 0")
      ->allow_extra_args(false);
  c.solve->add_option("-o,--output", c.solve_options.output, "write the potentials as i,potential CSV (atomically)");
  c.solve->add_option("--max-unknowns", c.solve_options.max_unknowns, "the most free points the direct solver takes")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100'000'000}));
  c.solve->add_flag("--json", c.solve_pipeline.json, "print the result as JSON");
  c.solve->add_flag("--quiet,-q", c.solve_pipeline.quiet, "no progress on the terminal");
}

void add_generate(CLI::App& app, Command_line& c) {
  c.generate = app.add_subcommand("generate", "write a random valid device of a seed as TOML, TetGen .poly or Gmsh .geo (docs/generate.md)");
  auto& g = c.generate_options;
  c.generate->add_option("--seed", g.seed, "the seed, 0 to 2^64 - 1: the same seed gives the same device everywhere")->required();
  c.generate->add_option("--regions", g.regions, "the number of regions")
      ->capture_default_str()
      ->check(CLI::Range(1, metree::generate::max_generated_regions));
  c.generate->add_option("--features", g.features, "comma-separated subset of boxes,extrusions,slanted,pyramids (default all)");
  c.generate->add_option("--format", g.format, "toml, poly (TetGen) or geo (Gmsh)")
      ->capture_default_str()
      ->check(CLI::IsMember({"toml", "poly", "geo"}));
  c.generate->add_option("-o,--output", g.output, "write the device to FILE (atomically) instead of stdout");
  c.generate->add_option("--invalid", g.invalid,
                         "put one fault of CLASS into the device, which metree then refuses: overlap, open, non-planar, flipped-face, repeated-vertex");
  c.shrink = app.add_subcommand("shrink", "the smallest valid device of FILE's regions on which COMMAND still fails (docs/generate.md)");
  auto& s = c.shrink_options;
  c.shrink->add_option("FILE", s.file, "the device (.toml) on which COMMAND fails")->required();
  c.shrink->add_option("--until", s.until, "a shell command that fails (exit status not 0) on a bad device; {} is replaced by its path")->required();
  c.shrink->add_option("--format", s.format, "what COMMAND is given, and the result written as: toml, poly (TetGen) or geo (Gmsh)")
      ->capture_default_str()
      ->check(CLI::IsMember({"toml", "poly", "geo"}));
  c.shrink->add_option("-o,--output", s.output, "where to write the smallest failing device (default FILE.shrunk.FORMAT)");
  c.shrink->add_option("--invalid", s.invalid,
                       "give COMMAND each candidate with one fault of CLASS, as metree generate --invalid makes it (the result is the faulty device)");
  c.shrink->add_option("--invalid-seed", s.invalid_seed, "the seed that chooses the faulty region: metree generate's --seed")
      ->capture_default_str();
  c.shrink->add_flag("--quiet,-q", s.quiet, "no progress on the terminal");
}

int run_explain(const Command_line& c) {
  const bool leaf_options = c.leaf_type || c.leaf_half_extents || c.leaf_key;
  if (c.topic != "leaf") {
    if (leaf_options) throw metree::cli::Usage_error("--type, --half-extents and --key are options of `metree explain leaf`");
    std::cout << (c.topic == "refinement" ? metree::element::explain_refinement() : metree::geometry::explain_cut_patterns());
    return 0;
  }
  if (!c.leaf_type || !c.leaf_half_extents || !c.leaf_key)
    throw metree::cli::Usage_error("explain leaf needs --type, --half-extents and --key");
  return metree::cli::run_explain_leaf({*c.leaf_type, *c.leaf_half_extents, *c.leaf_key});
}

int run_command(const Command_line& c) {
  using namespace metree::cli;
  if (*c.explain) return run_explain(c);
  if (*c.fit) return run_fit(c.fit_device, c.fit_depth);
  if (*c.refine) return run_refine(c.refine_options);
  if (*c.mesh) return run_mesh(c.mesh_pipeline, c.mesh_options);
  if (*c.check) return run_check(c.check_options);
  if (*c.solve) return run_solve(c.solve_pipeline, c.solve_options);
  if (*c.generate) return run_generate(c.generate_options);
  if (*c.shrink) return run_shrink(c.shrink_options);
  return exit_usage;
}

}  // namespace

int main(int argc, char** argv) {
  metree::cli::use_transparent_huge_pages(argv);
  report_resource_failures_as_errors();
  CLI::App app{"metree: exact mixed element tree meshes for the box method"};
  app.set_version_flag("--version,-V", std::string("metree ") + metree::version_string);
  app.require_subcommand(1);
  Command_line command_line;
  add_explain_and_fit(app, command_line);
  add_refine_and_mesh(app, command_line);
  add_check_and_solve(app, command_line);
  add_generate(app, command_line);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : exit_usage;
  }

  // Library errors to exit statuses (docs/cli.md); every message says what and where.
  try {
    return run_command(command_line);
  } catch (const metree::cli::Usage_error& e) {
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
  } catch (const std::bad_alloc&) {
    std::cerr << "metree: limit reached: out of memory (an allocation failed; lower the point count or raise the memory limit, ulimit -v)\n";
    return exit_limit;
  } catch (const std::exception& e) {
    std::cerr << "metree: internal error: " << e.what() << "\n";
    return exit_internal;
  }
}

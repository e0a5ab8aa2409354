// The command line's pipeline options as the library's typed values, and progress on the terminal.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "metree/kernel/errors.hpp"
#include "usage_error.hpp"

namespace metree::cli {
namespace {

/// The library's parsing of an option's exact value; what it refuses is a usage error here (exit 2).
template <class Parse>
auto usage_checked(Parse parse) {
  try {
    return parse();
  } catch (const Input_error& e) {
    throw Usage_error(e.what());
  }
}

geometry::Axis_lengths parse_lengths(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  return usage_checked([&] { return pipeline::parse_axis_lengths(parts, option); });
}

/// Progress on stderr: a line that the next one replaces while a stage runs, a line with the elapsed
/// time when it ends. "\x1b[K" clears what a longer line before it left.
pipeline::Progress terminal_progress() {
  pipeline::Progress progress;
  progress.update = [](const std::string& line) { std::cerr << "\r" << line << "\x1b[K" << std::flush; };
  progress.done = [](pipeline::Stage, const std::string& line, double seconds) {
    std::cerr << "\r" << line << elapsed(seconds) << "\x1b[K\n";
  };
  return progress;
}

}  // namespace

std::string elapsed(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, " (%.2f s)", seconds);
  return text;
}

pipeline::Pipeline_options to_pipeline_options(const Pipeline_command_options& o) {
  pipeline::Pipeline_options options;
  options.grid = o.device.grid;
  if (o.max_size) options.refinement.max_size = parse_lengths(*o.max_size, "--max-size");
  if (o.min_size) options.refinement.min_size = parse_lengths(*o.min_size, "--min-size");
  options.refinement.max_depth = o.max_depth;
  options.refinement.max_points = o.max_points;
  if (o.max_asinh_difference) options.refinement.max_asinh_difference =
        usage_checked([&] { return pipeline::parse_positive(*o.max_asinh_difference, "--max-asinh-difference"); });
  options.isotropic = o.isotropic;
  options.mesh.balance = o.balance;
  options.mesh.max_smoothing_loops = o.max_smoothing_loops;
  options.mesh.smoothing = !o.no_smoothing;
  options.mesh.threads = o.threads;
  options.mesh.check = o.check ? pipeline::Check_policy::always : o.no_check ? pipeline::Check_policy::never : pipeline::Check_policy::automatic;
  if (!o.quiet && isatty(STDERR_FILENO) == 1) options.progress = terminal_progress();
  return options;
}

}  // namespace metree::cli

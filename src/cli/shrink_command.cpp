// `metree shrink FILE --until COMMAND`: the smallest valid device file (regions, entries, vertices,
// coordinates) on which COMMAND still fails, written in the chosen format (docs/generate.md, "Shrinking").
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "metree/generate.hpp"
#include "metree/generate/polyhedra.hpp"
#include "metree/geometry/device_reader.hpp"
#include "usage_error.hpp"

namespace metree::cli {
namespace {

namespace fs = std::filesystem;

/// What COMMAND is given: the file, or with --invalid the file with its fault.
struct Candidate_writer {
  std::string format;
  std::string comment;
  std::optional<generate::Invalid_class> fault;
  std::uint64_t fault_seed = 0;

  /// The file as `format`: all of it as TOML; the device alone as .poly or .geo, which hold no
  /// refinement, doping or contacts. \throws std::logic_error when the device cannot be written as .poly
  /// or .geo, which includes faces that do not conform (checked before a fault is put in): such a PLC
  /// would fail for another reason than the input's.
  std::string text(const generate::Device_file& file) const {
    if (format != "toml") generate::detail::require_conforming_faces(file.device);
    generate::Device_file written = file;
    if (fault) written.device = generate::make_invalid(file.device, *fault, fault_seed);
    if (format == "toml") return generate::write_device_file_toml(written, comment);
    return generate::write_device(written.device, format, comment);
  }
};

/// COMMAND with every {} replaced by `path` (or `path` appended when it has none), run by /bin/sh.
bool command_fails(const std::string& command, const fs::path& path) {
  std::string line = command;
  const std::string quoted = "'" + path.string() + "'";  // the path is ours: no quote in it
  if (line.find("{}") == std::string::npos) line += " " + quoted;
  for (std::size_t at; (at = line.find("{}")) != std::string::npos;) line.replace(at, 2, quoted);
  const int status = std::system(line.c_str());
  if (status == -1) throw Io_error("cannot run the command '" + line + "'");
  return !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

std::size_t vertex_total(const geometry::Device& device) {
  std::size_t total = 0;
  for (const auto& region : device.regions) total += geometry::boundary(region.shape).vertices.size();
  return total;
}

/// "3 regions, 2 entries, 40 vertices".
std::string size_text(const generate::Device_file& f) {
  return std::to_string(f.device.regions.size()) + " regions, " + std::to_string(generate::entry_count(f)) + " entries, " +
         std::to_string(vertex_total(f.device)) + " vertices";
}

/// FILE's device, refinement and doping. Field files are renamed relative to the output's directory,
/// where the candidates are written.
generate::Device_file read_input(const Shrink_command_options& o, const fs::path& output) {
  generate::Device_file file;
  file.device = geometry::read_device_file(o.file);
  file.refinement = geometry::read_refinement_file(o.file, file.device);
  const fs::path input_directory = fs::absolute(o.file).parent_path();
  const fs::path output_directory = fs::absolute(output).parent_path();
  for (auto& field : file.refinement.refinement.fields)
    if (fs::path(field.csv_path).is_relative())
      field.csv_path = fs::relative(input_directory / field.csv_path, output_directory).string();
  if (o.format != "toml" && (generate::entry_count(file) > 0)) {
    if (!o.quiet)
      std::cerr << "shrink: a ." << o.format << " holds no contacts, refinement or doping: they are left out\n";
    file.device.contacts.clear();
    file.refinement = {};
  }
  return file;
}

}  // namespace

int run_shrink(const Shrink_command_options& o) {
  const fs::path input(o.file);
  // A .poly's regions come back from metree's reader as fitted polyhedra, not as the file's facets:
  // rewritten, they would be another PLC. TOML shapes come back as they were written.
  if (input.extension() != ".toml")
    throw Input_error(o.file + ": metree shrink reads .toml devices (metree generate --format toml writes the same device as its .poly)");
  const fs::path output = o.output ? fs::path(*o.output) : fs::path(input).replace_extension(".shrunk." + o.format);
  const generate::Device_file file = read_input(o, output);
  // Candidates live beside the output with the format's extension, as COMMAND expects them.
  const fs::path candidate = output.parent_path() / (".shrink-" + std::to_string(::getpid()) + "." + o.format);
  Candidate_writer writer{o.format, "shrunk by metree shrink from " + input.filename().string(), std::nullopt, 0};
  if (o.invalid) {
    try {
      writer.fault = parse_fault(*o.invalid, o.format);
    } catch (const Input_error& e) {
      throw Usage_error(std::string("--invalid: ") + e.what());
    }
    writer.fault_seed = parse_seed(o.invalid_seed, "--invalid-seed");
    writer.comment += " --invalid " + *o.invalid + " --invalid-seed " + o.invalid_seed;
  }
  try {
    writer.text(file);
  } catch (const Internal_error&) {
    throw;
  } catch (const std::logic_error& e) {
    throw Input_error(o.file + ": cannot write the device as ." + o.format + " (" + e.what() +
                      "): its regions must be convex and meet in whole faces");
  }
  int runs = 0;
  auto fails = [&](const generate::Device_file& f) {
    std::string text;
    try {
      text = writer.text(f);
    } catch (const Internal_error&) {
      throw;
    } catch (const std::logic_error&) {
      return false;  // a candidate that the format cannot hold is no candidate
    }
    io::write_file_atomically(candidate, text);
    ++runs;
    const bool failed = command_fails(o.until, candidate);
    if (!o.quiet) std::cerr << "shrink: " << size_text(f) << ": " << (failed ? "fails" : "passes") << "\n";
    return failed;
  };
  try {
    if (!fails(file)) throw Input_error(o.file + ": the command does not fail on the device itself; there is nothing to shrink");
    generate::Shrink_counts counts;
    const generate::Device_file smallest = generate::shrink_device_file(file, fails, &counts);
    fs::remove(candidate);
    io::write_file_atomically(output, writer.text(smallest));
    std::cout << "shrink: " << file.device.regions.size() << " regions -> " << smallest.device.regions.size() << ", "
              << generate::entry_count(file) << " entries -> " << generate::entry_count(smallest) << ", " << vertex_total(file.device) << " vertices -> "
              << vertex_total(smallest.device) << ", " << counts.coordinates_rounded << " coordinates rounded (" << runs
              << " runs of the command); wrote " << output.string() << "\n";
  } catch (...) {
    std::error_code ignored;
    fs::remove(candidate, ignored);
    throw;
  }
  return 0;
}

}  // namespace metree::cli

// `metree shrink FILE --until COMMAND`: the smallest valid device of FILE's regions on which COMMAND
// still fails, written in FILE's format (docs/generate.md, "Shrinking").
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "metree/generate.hpp"
#include "metree/geometry/device_reader.hpp"

namespace metree::cli {
namespace {

namespace fs = std::filesystem;

/// The device as `format` (toml, poly, geo).
std::string device_text(const geometry::Device& device, const std::string& format, const std::string& comment) {
  try {
    return generate::write_device(device, format, comment);
  } catch (const std::logic_error& e) {
    throw Input_error("cannot write the device as ." + format + " (" + e.what() + "): its regions must be convex and meet in whole faces");
  }
}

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

}  // namespace

int run_shrink(const Shrink_command_options& o) {
  const fs::path input(o.file);
  // A .poly's regions come back from metree's reader as fitted polyhedra, not as the file's facets:
  // rewritten, they would be another PLC. TOML shapes come back as they were written.
  if (input.extension() != ".toml")
    throw Input_error(o.file + ": metree shrink reads .toml devices (metree generate --format toml writes the same device as its .poly)");
  const geometry::Device device = geometry::read_device_file(o.file);
  const fs::path output = o.output ? fs::path(*o.output) : fs::path(input).replace_extension(".shrunk." + o.format);
  // Candidates live beside the output with the format's extension, as COMMAND expects them.
  const fs::path candidate = output.parent_path() / (".shrink-" + std::to_string(::getpid()) + "." + o.format);
  const std::string comment = "shrunk by metree shrink from " + input.filename().string();
  auto fails = [&](const geometry::Device& d) {
    io::write_file_atomically(candidate, device_text(d, o.format, comment));
    const bool failed = command_fails(o.until, candidate);
    if (!o.quiet) std::cerr << "shrink: " << d.regions.size() << " regions: " << (failed ? "fails" : "passes") << "\n";
    return failed;
  };
  int tries = 0;
  try {
    if (!fails(device)) throw Input_error(o.file + ": the command does not fail on the device itself; there is nothing to shrink");
    const geometry::Device smallest = generate::shrink_device(device, fails, &tries);
    fs::remove(candidate);
    io::write_file_atomically(output, device_text(smallest, o.format, comment));
    std::cout << "shrink: " << device.regions.size() << " regions -> " << smallest.regions.size() << " (" << tries + 1
              << " runs of the command); wrote " << output.string() << "\n";
  } catch (...) {
    std::error_code ignored;
    fs::remove(candidate, ignored);
    throw;
  }
  return 0;
}

}  // namespace metree::cli

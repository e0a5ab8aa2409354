// Reading mesh files by extension, and atomic writes (docs/io.md, "Files"): a temporary name in the
// target's directory, renamed into place, so that no reader ever sees a part of a file or directory.
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "metree/io.hpp"
#include "metree/kernel/errors.hpp"
#include "text.hpp"

namespace metree::io {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail_io(const std::string& what, const fs::path& path, int error = errno) {
  throw Io_error("cannot " + what + " '" + path.string() + "': " + std::strerror(error));
}

/// `path`'s directory ("." for a bare name), where its temporary twin must live for rename to be atomic.
fs::path directory_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

void write_all(int fd, std::string_view contents, const fs::path& path) {
  while (!contents.empty()) {
    const ssize_t written = ::write(fd, contents.data(), contents.size());
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) fail_io("write", path);
    contents.remove_prefix(static_cast<std::size_t>(written));
  }
}

/// Writes a new file `path` (it must not exist) without renaming; used inside a temporary directory.
void write_new_file(const fs::path& path, std::string_view contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail_io("create", path);
  try {
    write_all(fd, contents, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail_io("close", path);
}

/// The prefix of every temporary twin of `path`: ".NAME.metree-"; the creating process' id follows, so
/// that a later run can tell a twin left by a killed process from one being written now.
std::string temporary_prefix(const fs::path& path) { return "." + path.filename().string() + ".metree-"; }

/// A temporary twin of `path` for mkstemp or mkdtemp: ".NAME.metree-PID-XXXXXX" in `path`'s directory.
std::string temporary_template(const fs::path& path) {
  return (directory_of(path) / (temporary_prefix(path) + std::to_string(::getpid()) + "-XXXXXX")).string();
}

/// The process id in a twin's name, or 0 when the name is not one of ours.
pid_t creator_of(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return 0;
  const std::size_t dash = name.find('-', prefix.size());
  if (dash == std::string::npos || dash == prefix.size() || name.size() != dash + 7) return 0;
  pid_t pid = 0;
  for (std::size_t i = prefix.size(); i < dash; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i])) || pid > 99'999'999) return 0;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

/// Removes the twins of `path` whose creating process no longer exists (killed while writing, or
/// killed while removing the old directory after the swap). A live process' twin is left alone.
void remove_abandoned_temporaries(const fs::path& path) {
  const std::string prefix = temporary_prefix(path);
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory_of(path), error)) {
    const pid_t pid = creator_of(entry.path().filename().string(), prefix);
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
}

bool is_plain_file_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos && name.find('\0') == std::string::npos;
}

}  // namespace

std::string read_file(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw Io_error("cannot read '" + path.string() + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_io("open", path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail_io("read", path);
  return std::move(text).str();
}

Mesh read_mesh_file(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  Mesh mesh;
  if (extension == ".msh") {
    mesh = read_msh(read_file(path), path.string());
  } else if (extension == ".vtu") {
    mesh = read_vtu(read_file(path), path.string());
  } else if (extension == ".vtk") {
    mesh = read_vtk(read_file(path), path.string());
  } else if (extension == ".mesh") {
    mesh = read_medit(read_file(path), path.string());
  } else if (extension == ".node" || extension == ".ele") {
    const fs::path node = fs::path(path).replace_extension(".node"), ele = fs::path(path).replace_extension(".ele");
    const fs::path face = fs::path(path).replace_extension(".face");
    if (fs::exists(face)) mesh = read_tetgen(read_file(node), node.string(), read_file(ele), ele.string(), read_file(face), face.string());
    else mesh = read_tetgen(read_file(node), node.string(), read_file(ele), ele.string());
  } else {
    detail::fail(path.string(), 1, "E1001", "unknown mesh format " + detail::quoted_token(extension) + "; metree reads .msh, .vtu, .vtk, .mesh, .node/.ele");
  }
  const fs::path csv = directory_of(path) / "points.csv";
  if (fs::exists(csv)) {
    std::vector<Rational_point> exact = read_points_csv(read_file(csv), csv.string());
    if (exact.size() != mesh.points.size())
      detail::fail(csv.string(), 1, "E1022", "it has " + std::to_string(exact.size()) + " points, the mesh " + path.string() + " has " +
                                                std::to_string(mesh.points.size()));
    mesh.points = std::move(exact);
  }
  return mesh;
}

void write_file_atomically(const fs::path& path, std::string_view contents) {
  remove_abandoned_temporaries(path);
  std::string temporary = temporary_template(path);
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) fail_io("create a temporary file for", path);
  bool is_open = true;
  try {
    write_all(fd, contents, temporary);
    if (::fchmod(fd, 0644) != 0) fail_io("set the permissions of", temporary);
    is_open = false;
    if (::close(fd) != 0) fail_io("close", temporary);
    if (::rename(temporary.c_str(), path.c_str()) != 0) fail_io("rename the temporary file onto", path);
  } catch (...) {
    if (is_open) ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
}

void write_directory_atomically(const fs::path& dir, const std::map<std::string, std::string>& files) {
  for (const auto& [name, contents] : files)
    if (!is_plain_file_name(name)) throw Internal_error("write_directory_atomically: '" + name + "' is not a plain file name");
  remove_abandoned_temporaries(dir);
  std::string temporary = temporary_template(dir);
  if (::mkdtemp(temporary.data()) == nullptr) fail_io("create a temporary directory for", dir);
  std::error_code ignored;
  try {
    if (::chmod(temporary.c_str(), 0755) != 0) fail_io("set the permissions of", temporary);
    for (const auto& [name, contents] : files) write_new_file(fs::path(temporary) / name, contents);
    struct stat existing {};
    if (::lstat(dir.c_str(), &existing) != 0) {
      if (errno != ENOENT) fail_io("inspect", dir);
      if (::rename(temporary.c_str(), dir.c_str()) != 0) fail_io("rename the temporary directory onto", dir);
      return;
    }
    if (!S_ISDIR(existing.st_mode)) throw Io_error("cannot write '" + dir.string() + "': it exists and is not a directory");
    // Swap the new directory and the old one in one step, then remove the old one.
    if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) != 0) fail_io("replace", dir);
  } catch (...) {
    fs::remove_all(temporary, ignored);
    throw;
  }
  fs::remove_all(temporary, ignored);  // now the old directory
}

}  // namespace metree::io

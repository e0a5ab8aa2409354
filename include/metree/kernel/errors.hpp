#pragma once
// Error classes shared by every stage. Each maps to one exit status of the command line
// (docs/cli.md): invalid input 3, a limit reached 4, a file system failure 5, an internal error (a failed
// invariant) 6.
#include <stdexcept>
#include <string>

namespace metree {

/// The input is wrong: the message says what and where.
class Input_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An explicit limit was reached: the message names the limit, its value and how to raise it.
class Limit_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file or directory could not be read, written or renamed: the message names the path and the
/// system's reason. Not the input's fault (that is Input_error), nor metree's (Internal_error).
class Io_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An invariant of metree itself failed: a bug, never the user's fault.
class Internal_error : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace metree

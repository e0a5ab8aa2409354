// A fault injector preloaded into metree (LD_PRELOAD) by the fault-injection tests: it counts the
// process' writes to regular files, renames and removals, and kills the process or makes one call fail
// at a chosen one, without any hook in metree itself.
//
//   METREE_INJECT=kill:EVENT:N           SIGKILL at the N-th EVENT (a write first writes half its bytes)
//   METREE_INJECT=fail:EVENT:N:ERRNO     the N-th EVENT fails with ERRNO (ENOSPC, EIO, EACCES, EDQUOT)
//   METREE_INJECT_DENY=PATH              opening PATH fails with EACCES (an unreadable file, even for root)
//   METREE_INJECT_COUNT=FILE             at exit, write "write W rename R remove M" to FILE
//
// EVENT is write (on a regular file; the terminal and pipes are not counted), rename or remove.
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

enum Event { write_event, rename_event, remove_event, event_count };
const char* const event_names[event_count] = {"write", "rename", "remove"};

struct Plan {
  bool active = false;
  bool kill = false;
  Event event = write_event;
  long index = 0;
  int error = 0;
};

long counts[event_count];

int error_named(const std::string& name) {
  if (name == "ENOSPC") return ENOSPC;
  if (name == "EIO") return EIO;
  if (name == "EACCES") return EACCES;
  if (name == "EDQUOT") return EDQUOT;
  return EIO;
}

Plan read_plan() {
  Plan plan;
  const char* text = std::getenv("METREE_INJECT");
  if (text == nullptr) return plan;
  std::string fields[4];
  std::size_t n = 0;
  for (const char* p = text; *p != '\0' && n < 4; ++p) {
    if (*p == ':') ++n;
    else fields[n] += *p;
  }
  plan.kill = fields[0] == "kill";
  for (int e = 0; e < event_count; ++e)
    if (fields[1] == event_names[e]) plan.event = static_cast<Event>(e);
  plan.index = std::atol(fields[2].c_str());
  plan.error = error_named(fields[3]);
  plan.active = plan.index > 0;
  return plan;
}

const Plan& plan() {
  static const Plan p = read_plan();
  return p;
}

/// Counts an event; true when the plan strikes at it (after a kill there is nothing to return to).
bool strikes(Event event) {
  const long index = ++counts[event];
  const Plan& p = plan();
  return p.active && p.event == event && p.index == index;
}

template <class Function>
Function next(const char* name) {
  return reinterpret_cast<Function>(::dlsym(RTLD_NEXT, name));
}

bool denied(const char* path) {
  const char* deny = std::getenv("METREE_INJECT_DENY");
  return deny != nullptr && path != nullptr && std::strcmp(deny, path) == 0;
}

bool is_regular_file(int fd) {
  struct stat status {};
  return fd > 2 && ::fstat(fd, &status) == 0 && S_ISREG(status.st_mode);
}

/// A removal or rename: killed or failed as planned, else done by `call`.
template <class Call>
int removal_or_rename(Event event, Call call) {
  if (strikes(event)) {
    if (plan().kill) ::kill(::getpid(), SIGKILL);
    errno = plan().error;
    return -1;
  }
  return call();
}

struct Count_at_exit {
  ~Count_at_exit() {
    const char* file = std::getenv("METREE_INJECT_COUNT");
    if (file == nullptr) return;
    const int fd = ::open(file, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return;
    ::dprintf(fd, "write %ld rename %ld remove %ld\n", counts[write_event], counts[rename_event], counts[remove_event]);
    ::close(fd);
  }
} count_at_exit;

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buffer, size_t size) {
  static const auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
  if (is_regular_file(fd) && strikes(write_event)) {
    if (plan().kill) {
      real(fd, buffer, size / 2);
      ::kill(::getpid(), SIGKILL);
    }
    errno = plan().error;
    return -1;
  }
  return real(fd, buffer, size);
}

int rename(const char* from, const char* to) {
  static const auto real = next<int (*)(const char*, const char*)>("rename");
  return removal_or_rename(rename_event, [&] { return real(from, to); });
}

int renameat2(int from_dir, const char* from, int to_dir, const char* to, unsigned flags) {
  static const auto real = next<int (*)(int, const char*, int, const char*, unsigned)>("renameat2");
  return removal_or_rename(rename_event, [&] { return real(from_dir, from, to_dir, to, flags); });
}

int unlink(const char* path) {
  static const auto real = next<int (*)(const char*)>("unlink");
  return removal_or_rename(remove_event, [&] { return real(path); });
}

int rmdir(const char* path) {
  static const auto real = next<int (*)(const char*)>("rmdir");
  return removal_or_rename(remove_event, [&] { return real(path); });
}

int remove(const char* path) {
  static const auto real = next<int (*)(const char*)>("remove");
  return removal_or_rename(remove_event, [&] { return real(path); });
}

int unlinkat(int dir, const char* path, int flags) {
  static const auto real = next<int (*)(int, const char*, int)>("unlinkat");
  return removal_or_rename(remove_event, [&] { return real(dir, path, flags); });
}

// open and open64, fopen and fopen64: the same wrapper under both names (one for each ABI spelling).
#define METREE_INJECT_OPEN(name)                                                                             \
  int name(const char* path, int flags, ...) {                                                              \
    static const auto real = next<int (*)(const char*, int, ...)>(#name);                                   \
    if (denied(path)) {                                                                                     \
      errno = EACCES;                                                                                       \
      return -1;                                                                                            \
    }                                                                                                       \
    va_list arguments;                                                                                      \
    va_start(arguments, flags);                                                                             \
    const mode_t mode = (flags & (O_CREAT | O_TMPFILE)) != 0 ? static_cast<mode_t>(va_arg(arguments, int)) : 0; \
    va_end(arguments);                                                                                      \
    return real(path, flags, mode);                                                                         \
  }
#define METREE_INJECT_FOPEN(name)                                                 \
  FILE* name(const char* path, const char* mode) {                               \
    static const auto real = next<FILE* (*)(const char*, const char*)>(#name);   \
    if (denied(path)) {                                                          \
      errno = EACCES;                                                            \
      return nullptr;                                                            \
    }                                                                            \
    return real(path, mode);                                                     \
  }

METREE_INJECT_OPEN(open)
METREE_INJECT_OPEN(open64)
METREE_INJECT_FOPEN(fopen)
METREE_INJECT_FOPEN(fopen64)

}  // extern "C"

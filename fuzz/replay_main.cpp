// Replays fuzz inputs through a harness without libFuzzer, so any compiler can run the committed
// corpora under ctest (after H3's AFL_HARNESS_MAIN).
//
//   <harness>_replay PATH...
//
// Every PATH is an input file or a corpus directory, whose regular files are run in name order (names
// starting with '.' are skipped). A missing path, an unreadable file or a directory without inputs is
// an error: a corpus that reads as empty must fail, not pass. A failed oracle aborts the process.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool collect(const fs::path& path, std::vector<fs::path>& inputs) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_regular_file(status)) {
    inputs.push_back(path);
    return true;
  }
  if (!fs::is_directory(status)) {
    std::fprintf(stderr, "error: %s is neither an input file nor a corpus directory%s%s\n", path.c_str(),
                 error ? ": " : "", error ? error.message().c_str() : "");
    return false;
  }
  std::vector<fs::path> found;
  for (fs::directory_iterator it(path, error), end; !error && it != end; it.increment(error))
    if (it->is_regular_file() && it->path().filename().string().front() != '.') found.push_back(it->path());
  if (error) {
    std::fprintf(stderr, "error: cannot list corpus directory %s: %s\n", path.c_str(), error.message().c_str());
    return false;
  }
  if (found.empty()) {
    std::fprintf(stderr, "error: corpus directory %s holds no inputs\n", path.c_str());
    return false;
  }
  std::sort(found.begin(), found.end());
  inputs.insert(inputs.end(), found.begin(), found.end());
  return true;
}

bool read_bytes(const fs::path& path, std::vector<std::uint8_t>& bytes) {
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (error) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return in.gcount() == static_cast<std::streamsize>(bytes.size()) && in.peek() == std::ifstream::traits_type::eof();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIRECTORY_OR_INPUT...\n", argc > 0 ? argv[0] : "replay");
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i)
    if (!collect(argv[i], inputs)) return 1;

  std::size_t rejected = 0, bytes_total = 0;
  for (const auto& path : inputs) {
    std::vector<std::uint8_t> bytes;
    if (!read_bytes(path, bytes)) {
      std::fprintf(stderr, "error: cannot read %s\n", path.c_str());
      return 1;
    }
    // The input is announced first so that an abort names it.
    std::fprintf(stderr, "running %s (%zu bytes)\n", path.c_str(), bytes.size());
    std::fflush(stderr);
    // The buffer has exactly the input's size, so that a sanitizer sees any read past its end.
    static const std::uint8_t empty_input = 0;
    if (LLVMFuzzerTestOneInput(bytes.empty() ? &empty_input : bytes.data(), bytes.size()) == -1) ++rejected;
    bytes_total += bytes.size();
  }
  std::printf("%s: ran %zu inputs (%zu bytes; %zu rejected as useless, which libFuzzer would not keep)\n",
              fs::path(argv[0]).filename().c_str(), inputs.size(), bytes_total, rejected);
  return 0;
}

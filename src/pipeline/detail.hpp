#pragma once
// What the pipeline's sources share (internal).
#include <chrono>
#include <cstdint>
#include <vector>

#include "metree/pipeline.hpp"

namespace metree::pipeline::detail {

/// Seconds since construction or the last lap.
class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// box_volume and, when the device has doping, net_doping at every point of the result's mesh.
/// \pre the result has a mesh and box data.
std::vector<Point_field> point_fields(const Pipeline_result& result);

/// Peak resident memory of this process in bytes (getrusage), 0 when unknown.
std::uint64_t peak_memory_bytes();

}  // namespace metree::pipeline::detail

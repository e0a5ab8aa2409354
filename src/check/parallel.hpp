#pragma once
// The checkers' parallel loops are the kernel's (include/metree/kernel/parallel.hpp).
#include "metree/kernel/parallel.hpp"

namespace metree::check::detail {
using parallel::concatenated;
using parallel::parallel_chunks;
using parallel::parallel_concatenation;
using parallel::thread_count;
}  // namespace metree::check::detail

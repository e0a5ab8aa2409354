#pragma once
// A deterministic parallel loop: [0, n) is cut into chunks that threads take
// in turn; each chunk's result is kept at its chunk's place, so that concatenating them gives the
// sequential order whatever the thread count. std::thread is enough for loops of independent
// iterations and keeps the stages free of a scheduler dependency (oneTBB is not needed for this).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace metree::parallel {

/// `threads` 0 means one per core.
inline unsigned thread_count(unsigned threads) {
  return threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

/// body(begin, end) -> Result for consecutive ranges covering [0, n); the results in range order.
template <class Result, class Body>
std::vector<Result> parallel_chunks(std::size_t n, unsigned threads, const Body& body) {
  const unsigned workers = thread_count(threads);
  // Several chunks per thread even out cells of unequal cost; one chunk when there is one thread.
  const std::size_t chunks = workers == 1 ? 1 : std::min<std::size_t>(n, std::size_t{workers} * 16);
  std::vector<Result> results(std::max<std::size_t>(chunks, 1));
  if (n == 0) return results;
  const auto run_chunk = [&](std::size_t k) { results[k] = body(n * k / chunks, n * (k + 1) / chunks); };
  if (workers == 1) {
    run_chunk(0);
    return results;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (std::size_t k = next++; k < chunks; k = next++) {
      try {
        run_chunk(k);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  // A thread that cannot be started (no memory for its stack) only means fewer workers: the chunks and
  // so the results are the same.
  try {
    for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {
  }
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

/// The per-chunk vectors of parallel_chunks, concatenated.
template <class T>
std::vector<T> concatenated(std::vector<std::vector<T>> parts) {
  std::vector<T> all;
  for (std::vector<T>& part : parts) all.insert(all.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
  return all;
}

/// The vectors per_item(i) for i in [0, n), concatenated in the order of i, computed on `threads` threads.
template <class T, class Per_item>
std::vector<T> parallel_concatenation(std::size_t n, unsigned threads, const Per_item& per_item) {
  return concatenated(parallel_chunks<std::vector<T>>(n, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<T> found;
    for (std::size_t i = begin; i < end; ++i) {
      std::vector<T> of_item = per_item(i);
      found.insert(found.end(), std::make_move_iterator(of_item.begin()), std::make_move_iterator(of_item.end()));
    }
    return found;
  }));
}

/// per_item(i) for every i in [0, n), on `threads` threads; per_item must touch only what belongs to i.
template <class Per_item>
void parallel_for(std::size_t n, unsigned threads, const Per_item& per_item) {
  parallel_chunks<char>(n, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) per_item(i);
    return char{};
  });
}

}  // namespace metree::parallel

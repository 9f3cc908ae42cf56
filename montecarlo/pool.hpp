#pragma once
// Deterministic parallel map over sample indices.
//
// parallel_map(begin, end, threads, f) evaluates f(i) for every i in
// [begin, end) on `threads` worker threads (work is handed out in small chunks
// through an atomic counter) and returns the results in index order. Because
// f(i) may depend only on i (each sample seeds its own randomness from
// (seed, i)), the output is byte-identical for any thread count. If some f(i)
// throws, the exception of the smallest such i is rethrown after all workers
// have stopped (also independent of the thread count).
//
// Progress: an optional callback is called from the calling thread about five
// times per second with the number of finished samples.
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace ftaudit::montecarlo {

using ProgressFn = std::function<void(std::uint64_t done, std::uint64_t total, double elapsed_s)>;

/// Number of worker threads to use: `requested` if > 0, else hardware concurrency (>= 1).
unsigned resolve_threads(int requested);

template <class R>
std::vector<R> parallel_map(std::uint64_t begin, std::uint64_t end, unsigned threads,
                            const std::function<R(std::uint64_t)>& f, const ProgressFn& progress = {});

/// Implementation detail: runs task(i) for i in [begin, end); returns the
/// exception of the smallest failing index (or null). With stop, no chunk is handed out
/// once stop() is true; the chunks in flight finish, so the finished indices are exactly
/// [begin, *finished_end) (chunks are handed out in index order).
std::exception_ptr parallel_for_index(std::uint64_t begin, std::uint64_t end, unsigned threads,
                                      const std::function<void(std::uint64_t)>& task, const ProgressFn& progress,
                                      const std::function<bool()>& stop = {}, std::uint64_t* finished_end = nullptr);

/// parallel_map that stops early when stop() becomes true: the results of [begin, k), in
/// index order, for the finished prefix k <= end.
template <class R>
std::vector<R> parallel_map_until(std::uint64_t begin, std::uint64_t end, unsigned threads,
                                  const std::function<R(std::uint64_t)>& f, const ProgressFn& progress,
                                  const std::function<bool()>& stop) {
  std::vector<R> out(end > begin ? end - begin : 0);
  std::uint64_t k = end;
  auto err = parallel_for_index(
      begin, end, threads, [&](std::uint64_t i) { out[i - begin] = f(i); }, progress, stop, &k);
  if (err) std::rethrow_exception(err);
  out.resize(k > begin ? k - begin : 0);
  return out;
}

template <class R>
std::vector<R> parallel_map(std::uint64_t begin, std::uint64_t end, unsigned threads,
                            const std::function<R(std::uint64_t)>& f, const ProgressFn& progress) {
  std::vector<R> out(end > begin ? end - begin : 0);
  auto err = parallel_for_index(
      begin, end, threads, [&](std::uint64_t i) { out[i - begin] = f(i); }, progress);
  if (err) std::rethrow_exception(err);
  return out;
}

/// A text progress bar for a terminal: "[=====>    ] 1234/10000  812.3/s  ETA 10.8 s".
std::string progress_line(std::uint64_t done, std::uint64_t total, double elapsed_s);
/// True when stderr is a terminal (the bar is drawn only then).
bool stderr_is_tty();
/// A ProgressFn drawing progress_line on stderr if it is a terminal, else empty.
ProgressFn terminal_progress(const std::string& label);

}  // namespace ftaudit::montecarlo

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
// parallel_stream(begin, end, threads, f, sink) evaluates the same way but hands each result
// to sink in index order as soon as it and all before it are done, through a reorder buffer
// of stream_window() = O(threads) slots: a worker whose chunk would run more than the window
// ahead of the next row to write waits. Memory is independent of end - begin.
//
// Progress: an optional callback is called from the calling thread about five
// times per second with the number of finished samples.
#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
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
/// With admit, a worker calls admit(lo, hi) after taking the chunk [lo, hi) and before running it;
/// admit may block, and a false return abandons the chunk and ends the worker.
std::exception_ptr parallel_for_index(std::uint64_t begin, std::uint64_t end, unsigned threads,
                                      const std::function<void(std::uint64_t)>& task, const ProgressFn& progress,
                                      const std::function<bool()>& stop = {}, std::uint64_t* finished_end = nullptr,
                                      const std::function<bool(std::uint64_t, std::uint64_t)>& admit = {});

/// The chunk parallel_for_index hands out for this range and thread count, and the reorder
/// window of parallel_stream (2 chunks per worker, at least one chunk).
std::uint64_t pool_chunk(std::uint64_t begin, std::uint64_t end, unsigned threads);
std::uint64_t stream_window(std::uint64_t begin, std::uint64_t end, unsigned threads);

/// f(i) for i in [begin, end) on `threads` workers; sink(result) in index order (called under
/// a lock, from the worker that completes the next row). Stops like parallel_map_until; returns
/// the end of the finished (and sunk) prefix. If f or sink throws, the exception of the
/// smallest failing index is rethrown once the workers stopped; the rows before it were sunk.
template <class R>
std::uint64_t parallel_stream(std::uint64_t begin, std::uint64_t end, unsigned threads,
                              const std::function<R(std::uint64_t)>& f, const std::function<void(R&&)>& sink,
                              const ProgressFn& progress = {}, const std::function<bool()>& stop = {}) {
  if (end <= begin) return begin;
  const std::uint64_t window = stream_window(begin, end, threads);
  std::vector<R> slot(static_cast<std::size_t>(window));
  std::vector<char> state(static_cast<std::size_t>(window), 0);  // 0 empty, 1 ready, 2 failed
  std::mutex mu;
  std::condition_variable cv;
  std::uint64_t written = begin;
  std::uint64_t failed_at = std::numeric_limits<std::uint64_t>::max();
  auto at = [&](std::uint64_t i) { return static_cast<std::size_t>(i % window); };
  auto admit = [&](std::uint64_t lo, std::uint64_t hi) {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait(lock, [&] { return hi <= written + window || lo >= failed_at; });
    return lo < failed_at;
  };
  auto fail = [&](std::uint64_t i) {
    std::lock_guard<std::mutex> lock(mu);
    failed_at = std::min(failed_at, i);
    state[at(i)] = 2;
    cv.notify_all();
  };
  auto task = [&](std::uint64_t i) {
    R r;
    try {
      r = f(i);
    } catch (...) {
      fail(i);
      throw;
    }
    std::lock_guard<std::mutex> lock(mu);
    slot[at(i)] = std::move(r);
    state[at(i)] = 1;
    while (written < end && state[at(written)] == 1) {
      try {
        sink(std::move(slot[at(written)]));
      } catch (...) {
        failed_at = std::min(failed_at, written);
        state[at(written)] = 2;
        cv.notify_all();
        throw;
      }
      slot[at(written)] = R{};
      state[at(written)] = 0;
      ++written;
    }
    cv.notify_all();
  };
  std::uint64_t k = end;
  auto err = parallel_for_index(begin, end, threads, task, progress, stop, &k, admit);
  if (err) std::rethrow_exception(err);
  return written;
}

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

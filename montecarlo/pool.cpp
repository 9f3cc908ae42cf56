#include "montecarlo/pool.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>

namespace ftaudit::montecarlo {

unsigned resolve_threads(int requested) {
  if (requested > 0) return static_cast<unsigned>(requested);
  const unsigned hc = std::thread::hardware_concurrency();
  return hc == 0 ? 1U : hc;
}

namespace {
unsigned effective_threads(std::uint64_t total, unsigned threads) {
  return std::max(1U, std::min<unsigned>(threads, static_cast<unsigned>(std::min<std::uint64_t>(total, 4096))));
}
}  // namespace

std::uint64_t pool_chunk(std::uint64_t begin, std::uint64_t end, unsigned threads) {
  const std::uint64_t total = end > begin ? end - begin : 0;
  return std::clamp<std::uint64_t>(total / (static_cast<std::uint64_t>(effective_threads(total, threads)) * 64), 1,
                                   256);
}

std::uint64_t stream_window(std::uint64_t begin, std::uint64_t end, unsigned threads) {
  const std::uint64_t total = end > begin ? end - begin : 0;
  return 2 * static_cast<std::uint64_t>(effective_threads(total, threads)) * pool_chunk(begin, end, threads);
}

std::exception_ptr parallel_for_index(std::uint64_t begin, std::uint64_t end, unsigned threads,
                                      const std::function<void(std::uint64_t)>& task, const ProgressFn& progress,
                                      const std::function<bool()>& stop, std::uint64_t* finished_end,
                                      const std::function<bool(std::uint64_t, std::uint64_t)>& admit) {
  if (finished_end) *finished_end = end;
  if (end <= begin) return nullptr;
  const std::uint64_t total = end - begin;
  const std::uint64_t chunk = pool_chunk(begin, end, threads);
  threads = effective_threads(total, threads);
  std::atomic<std::uint64_t> next{begin};
  std::atomic<std::uint64_t> done{0};
  std::mutex mu;
  std::condition_variable cv;
  std::uint64_t first_bad = std::numeric_limits<std::uint64_t>::max();
  std::exception_ptr first_err;
  std::atomic<unsigned> running{threads};

  auto worker = [&] {
    for (;;) {
      if (stop && stop()) break;
      const std::uint64_t lo = next.fetch_add(chunk);
      if (lo >= end) break;
      const std::uint64_t hi = std::min(end, lo + chunk);
      if (admit && !admit(lo, hi)) break;
      for (std::uint64_t i = lo; i < hi; ++i) {
        try {
          task(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mu);
          if (i < first_bad) {
            first_bad = i;
            first_err = std::current_exception();
          }
        }
      }
      done.fetch_add(hi - lo);
    }
    if (running.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mu);
      cv.notify_all();
    }
  };

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned k = 0; k < threads; ++k) pool.emplace_back(worker);
  bool drawn_partial = false;
  if (progress) {
    std::unique_lock<std::mutex> lock(mu);
    while (running.load() != 0) {
      cv.wait_for(lock, std::chrono::milliseconds(200));
      if (running.load() == 0) break;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      lock.unlock();
      progress(done.load(), total, el);
      drawn_partial = true;
      lock.lock();
    }
  }
  for (auto& t : pool) t.join();
  if (finished_end) *finished_end = std::min(next.load(), end);
  if (progress && drawn_partial)  // the final line (ends the bar with a newline)
    progress(total, total, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return first_err;
}

std::string progress_line(std::uint64_t done, std::uint64_t total, double elapsed_s) {
  constexpr int width = 30;
  const double frac = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  const int fill = static_cast<int>(frac * width);
  std::string bar(static_cast<std::size_t>(width), ' ');
  for (int k = 0; k < fill && k < width; ++k) bar[static_cast<std::size_t>(k)] = '=';
  if (fill < width) bar[static_cast<std::size_t>(fill)] = '>';
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%s] %llu/%llu  %.1f/s  ETA %.1f s", bar.c_str(),
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), rate, eta);
  return buf;
}

bool stderr_is_tty() {
  return ::isatty(STDERR_FILENO) == 1;
}

ProgressFn terminal_progress(const std::string& label) {
  if (!stderr_is_tty()) return {};
  return [label](std::uint64_t done, std::uint64_t total, double el) {
    std::fprintf(stderr, "\r%s %s", label.c_str(), progress_line(done, total, el).c_str());
    if (done >= total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

}  // namespace ftaudit::montecarlo

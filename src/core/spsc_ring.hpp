#pragma once
// Single-producer single-consumer ring of fixed capacity (a power of two).
//   The producer fills slot() and publish()es it; the consumer reads front() and pop()s it.
//   Items arrive in the order they were published. head_ (written only by the producer) and
//   tail_ (written only by the consumer) count published and consumed items; a store with
//   release order publishes the slot's contents, the matching acquire load sees them.
// Each side keeps its last reading of the other side's counter and reads the shared one
// again only when that reading says it must wait, so the counters' cache lines move between
// cores about once per wait instead of once per item (measured here: 112 ns an item
// with a fresh reading per item). A side that must wait spins with a pause and, after
// kSpins rounds, yields its core between readings (std::atomic::wait on a 64-bit counter
// goes through libstdc++'s mutex-based proxy wait: 400 ns an item). The closed loop uses it
// to hand the output grid's evaluations to a second thread (src/sim/simulate.cpp,
// RunOptions::threads).
#include <atomic>
#include <cstddef>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ftaudit {

template <class T>
class SpscRing {
 public:
  explicit SpscRing(std::size_t capacity) : buf_(capacity), mask_(capacity - 1) {
    if (capacity < 2 || (capacity & (capacity - 1)) != 0)
      throw std::invalid_argument("SpscRing: capacity = " + std::to_string(capacity) +
                                  " (allowed: a power of two >= 2)");
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return buf_.size(); }

  // --- producer ---------------------------------------------------------------
  /// The next free slot (waits while the ring is full); publish() makes it visible.
  T& slot() {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_seen_ == buf_.size())
      wait_until([&] { return h - (tail_seen_ = tail_.load(std::memory_order_acquire)) < buf_.size(); });
    return buf_[h & mask_];
  }
  void publish() { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  // --- consumer ---------------------------------------------------------------
  /// The oldest published item (waits while the ring is empty); pop() frees its slot.
  const T& front() {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (head_seen_ == t) wait_until([&] { return (head_seen_ = head_.load(std::memory_order_acquire)) != t; });
    return buf_[t & mask_];
  }
  void pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }
  template <class Ready>
  static void wait_until(Ready ready) {
    constexpr int kSpins = 4096;
    for (int i = 0; !ready(); ++i) {
      if (i < kSpins) pause();
      else std::this_thread::yield();
    }
  }

  std::vector<T> buf_;
  std::size_t mask_;
  // One cache line per side, holding what that side writes.
  alignas(64) std::atomic<std::size_t> head_{0};  // the producer's: items published
  std::size_t tail_seen_ = 0;                      // the producer's last reading of tail_
  alignas(64) std::atomic<std::size_t> tail_{0};  // the consumer's: items consumed
  std::size_t head_seen_ = 0;                      // the consumer's last reading of head_
};

}  // namespace ftaudit

#pragma once
// Single-producer single-consumer ring of fixed capacity (a power of two).
//   The producer fills slot() and publish()es it; the consumer reads front() and pop()s it.
//   Items arrive in the order they were published. head_ (written only by the producer) and
//   tail_ (written only by the consumer) count visible and consumed items; a store with
//   release order makes the slots' contents visible, the matching acquire load sees them.
//   With batch > 1 the producer stores head_ once per batch (and in flush(), which it calls
//   itself before it waits on a full ring; the last items need a flush() too).
// Each side keeps its last reading of the other side's counter and reads the shared one
// again only when that reading says it must wait, so the counters' cache lines move between
// cores about once per wait instead of once per item (measured here: 112 ns an item
// with a fresh reading per item). A side that must wait spins with a pause and, after
// kSpins rounds, yields its core between readings (std::atomic::wait on a 64-bit counter
// goes through libstdc++'s mutex-based proxy wait: 400 ns an item). The closed loop uses two:
// the output grid's evaluations go to a second thread, the FTDO's steps come back from it
// (src/sim/simulate.cpp, RunOptions::threads).
#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ftaudit {

/// Waiting without work: kSpins pauses, then yields of the core between the checks.
class Backoff {
 public:
  void wait() {
    if (n_ < kSpins) {
      ++n_;
#if defined(__x86_64__) || defined(__i386__)
      _mm_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
  void reset() {
    n_ = 0;
  }

 private:
  static constexpr int kSpins = 4096;
  int n_ = 0;
};

template <class T>
class SpscRing {
 public:
  /// batch: the producer makes its items visible batch at a time (flush() sooner), so the
  /// line holding the published count moves once per batch.
  explicit SpscRing(std::size_t capacity, std::size_t batch = 1) : buf_(capacity), mask_(capacity - 1), batch_(batch) {
    if (capacity < 2 || (capacity & (capacity - 1)) != 0)
      throw std::invalid_argument("SpscRing: capacity = " + std::to_string(capacity) +
                                  " (allowed: a power of two >= 2)");
    if (batch < 1 || batch > capacity)
      throw std::invalid_argument("SpscRing: batch = " + std::to_string(batch) + " (allowed: 1 to the capacity " +
                                  std::to_string(capacity) + ")");
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t capacity() const { return buf_.size(); }

  // --- producer ---------------------------------------------------------------
  /// The next free slot (waits while the ring is full); publish() hands it over.
  T& slot() {
    for (Backoff b;; b.wait())
      if (T* s = try_slot()) return *s;
  }
  /// slot() without waiting: nullptr while the ring is full.
  T* try_slot() {
    if (filled_ - tail_seen_ == buf_.size()) {
      flush();  // the consumer may be waiting for exactly these
      tail_seen_ = tail_.load(std::memory_order_acquire);
      if (filled_ - tail_seen_ == buf_.size()) return nullptr;
    }
    return &buf_[filled_ & mask_];
  }
  /// The slot from slot() is filled; visible to the consumer at the latest batch items later.
  void publish() {
    if (++filled_ - published_ >= batch_) flush();
  }
  /// Makes every published item visible now.
  void flush() {
    if (published_ == filled_) return;
    published_ = filled_;
    head_.store(filled_, std::memory_order_release);
  }

  // --- consumer ---------------------------------------------------------------
  /// The oldest published item (waits while the ring is empty); pop() frees its slot.
  const T& front() {
    for (Backoff b;; b.wait())
      if (const T* f = try_front()) return *f;
  }
  /// front() without waiting: nullptr while the ring is empty.
  const T* try_front() {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (head_seen_ == t && (head_seen_ = head_.load(std::memory_order_acquire)) == t) return nullptr;
    return &buf_[t & mask_];
  }
  void pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  std::vector<T> buf_;
  std::size_t mask_;
  std::size_t batch_;
  // Four cache lines: each shared counter alone on its line (the other side reads it while it
  // waits), each side's own counters on a line of their own. A private counter next to a
  // shared one was a miss at every item (measured: the grid worker then saved nothing).
  alignas(64) std::atomic<std::size_t> head_{0};  // written by the producer: items visible
  alignas(64) std::size_t filled_ = 0;            // the producer's: items filled,
  std::size_t published_ = 0;                     //   head_ as last stored,
  std::size_t tail_seen_ = 0;                     //   its last reading of tail_
  alignas(64) std::atomic<std::size_t> tail_{0};  // written by the consumer: items consumed
  alignas(64) std::size_t head_seen_ = 0;         // the consumer's last reading of head_
  char pad_[64 - sizeof(std::size_t)] = {};       // keeps what follows the ring off that line
};

}  // namespace ftaudit

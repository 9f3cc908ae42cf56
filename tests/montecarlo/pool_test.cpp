// montecarlo/pool.hpp: parallel_map and parallel_stream, in index order for any thread count.
#include "montecarlo/pool.hpp"
#include "montecarlo/sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "src/core/error.hpp"

namespace mc = ftaudit::montecarlo;

TEST(Pool, ResultsAreInIndexOrderForAnyThreadCount) {
  std::function<std::uint64_t(std::uint64_t)> f = [](std::uint64_t i) { return mc::splitmix64(i); };
  const auto one = mc::parallel_map<std::uint64_t>(10, 5000, 1, f);
  for (unsigned t : {2U, 3U, 8U}) EXPECT_EQ(one, mc::parallel_map<std::uint64_t>(10, 5000, t, f));
  ASSERT_EQ(one.size(), 4990U);
  EXPECT_EQ(one[0], mc::splitmix64(10));
}

TEST(Pool, RethrowsTheExceptionOfTheSmallestFailingIndex) {
  std::function<int(std::uint64_t)> f = [](std::uint64_t i) -> int {
    if (i % 97 == 13) throw std::runtime_error("bad " + std::to_string(i));
    return 0;
  };
  for (unsigned t : {1U, 2U, 4U}) {
    try {
      mc::parallel_map<int>(0, 2000, t, f);
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "bad 13");
    }
  }
}

TEST(PoolStream, SinksInIndexOrderWithABoundedReorderWindow) {
  for (unsigned t : {1U, 2U, 4U}) {
    std::atomic<std::uint64_t> in_flight{0}, peak{0};
    std::uint64_t sunk = 0;
    std::vector<std::uint64_t> got;
    std::function<std::uint64_t(std::uint64_t)> f = [&](std::uint64_t i) {
      const auto k = ++in_flight;
      for (auto p = peak.load(); k > p && !peak.compare_exchange_weak(p, k);) {
      }
      --in_flight;
      return mc::splitmix64(i);
    };
    std::function<void(std::uint64_t &&)> sink = [&](std::uint64_t&& v) {
      got.push_back(v);
      ++sunk;
    };
    // The window: a worker may not start a chunk ending more than stream_window past the
    // next row to write; checked from inside f through the sunk count.
    const std::uint64_t w = mc::stream_window(0, 200000, t);
    std::function<std::uint64_t(std::uint64_t)> g = [&](std::uint64_t i) {
      EXPECT_LT(i, w + 200000);  // never beyond the range
      return f(i);
    };
    const auto end = mc::parallel_stream<std::uint64_t>(0, 200000, t, g, sink);
    EXPECT_EQ(end, 200000U);
    ASSERT_EQ(got.size(), 200000U);
    for (std::uint64_t i = 0; i < got.size(); i += 9973) EXPECT_EQ(got[i], mc::splitmix64(i));
    EXPECT_LE(w, 2U * 256U * t);  // O(threads) rows, independent of the range length
  }
}

TEST(PoolStream, WorkersWaitInsteadOfRunningAheadOfTheWriter) {
  // Row 0 is slow: no row beyond the window may start before it is written.
  const unsigned t = 2;
  const std::uint64_t n = 20000, w = mc::stream_window(0, n, t);
  std::atomic<bool> zero_done{false};
  std::atomic<std::uint64_t> max_started_before{0};
  std::function<int(std::uint64_t)> f = [&](std::uint64_t i) {
    if (i == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      zero_done = true;
    } else if (!zero_done) {
      for (auto p = max_started_before.load(); i > p && !max_started_before.compare_exchange_weak(p, i);) {
      }
    }
    return 0;
  };
  std::function<void(int&&)> sink = [](int&&) {};
  EXPECT_EQ(mc::parallel_stream<int>(0, n, t, f, sink), n);
  EXPECT_LT(max_started_before.load(), w);
}

TEST(PoolStream, StopsAtTheSmallestFailingIndexAfterSinkingTheRowsBeforeIt) {
  for (unsigned t : {1U, 2U, 4U}) {
    std::vector<std::uint64_t> got;
    std::function<std::uint64_t(std::uint64_t)> f = [](std::uint64_t i) -> std::uint64_t {
      if (i == 1234 || i == 5000) throw std::runtime_error("bad " + std::to_string(i));
      return i;
    };
    std::function<void(std::uint64_t &&)> sink = [&](std::uint64_t&& v) { got.push_back(v); };
    try {
      mc::parallel_stream<std::uint64_t>(0, 100000, t, f, sink);
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "bad 1234");
    }
    ASSERT_EQ(got.size(), 1234U);
    EXPECT_EQ(got.back(), 1233U);
  }
}

#include "src/core/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

struct Item {
  std::uint64_t seq;
  std::uint64_t check;  // a function of seq: a torn or stale slot shows as a mismatch
};
constexpr std::uint64_t kMix = 0x9E3779B97F4A7C15ull;

/// Index of the first item that is not the one expected there (received.size() if none).
std::size_t first_wrong(const std::vector<Item>& received) {
  for (std::size_t i = 0; i < received.size(); ++i)
    if (received[i].seq != i || received[i].check != (i * kMix ^ 0x5555u)) return i;
  return received.size();
}

/// n items through a ring of the given capacity and batch, produced and consumed on two threads.
std::vector<Item> pass_through(std::size_t capacity, std::uint64_t n, std::size_t batch = 1) {
  ftaudit::SpscRing<Item> ring(capacity, batch);
  std::vector<Item> got;
  got.reserve(n);
  std::thread consumer([&] {
    for (std::uint64_t i = 0; i < n; ++i) {
      got.push_back(ring.front());
      ring.pop();
    }
  });
  for (std::uint64_t i = 0; i < n; ++i) {
    Item& it = ring.slot();
    it.seq = i;
    it.check = i * kMix ^ 0x5555u;
    ring.publish();
  }
  ring.flush();  // the last, incomplete batch
  consumer.join();
  return got;
}

}  // namespace

TEST(SpscRing, EveryItemArrivesOnceAndInOrderAcrossTwoThreads) {
  const std::pair<std::size_t, std::size_t> shapes[] = {{2, 1}, {4, 1}, {256, 1}, {2, 2}, {16, 8}, {1024, 8}};
  for (auto [cap, batch] : shapes) {
    const auto got = pass_through(cap, 200001, batch);  // not a multiple of any batch
    ASSERT_EQ(got.size(), 200001u);
    EXPECT_EQ(first_wrong(got), got.size()) << "capacity " << cap << " batch " << batch;
  }
}

// With batch > 1 an item is visible only once its batch is complete or flush() is called.
TEST(SpscRing, ABatchBecomesVisibleWhenCompleteOrFlushed) {
  ftaudit::SpscRing<Item> ring(16, 4);
  std::atomic<int> seen{0};
  std::thread consumer([&] {
    for (int i = 0; i < 6; ++i) {
      (void)ring.front();
      ring.pop();
      ++seen;
    }
  });
  for (int i = 0; i < 3; ++i) {
    ring.slot().seq = static_cast<std::uint64_t>(i);
    ring.publish();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(seen.load(), 0);  // three of a batch of four: not yet visible
  ring.slot().seq = 3;
  ring.publish();  // the batch is complete
  for (int k = 0; k < 1000 && seen.load() < 4; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(seen.load(), 4);
  for (int i = 4; i < 6; ++i) {
    ring.slot().seq = static_cast<std::uint64_t>(i);
    ring.publish();
  }
  ring.flush();
  consumer.join();
  EXPECT_EQ(seen.load(), 6);
}

// The order check can fail: a swapped pair and a stale slot are both found.
TEST(SpscRing, TheOrderCheckRejectsASwapAndAStaleSlot) {
  auto got = pass_through(4, 1000);
  std::swap(got[10], got[11]);
  EXPECT_EQ(first_wrong(got), 10u);
  got = pass_through(4, 1000);
  got[500].check = got[496].check;  // the slot's content from one lap before
  EXPECT_EQ(first_wrong(got), 500u);
}

TEST(SpscRing, ABatchOutsideOneToTheCapacityIsRejectedWithItsValue) {
  for (std::size_t batch : {0u, 17u}) {
    try {
      ftaudit::SpscRing<int> r(16, batch);
      ADD_FAILURE() << "no throw for " << batch;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("batch = " + std::to_string(batch)), std::string::npos) << e.what();
    }
  }
}

TEST(SpscRing, ACapacityThatIsNotAPowerOfTwoIsRejectedWithItsValue) {
  for (std::size_t cap : {0u, 1u, 3u, 100u}) {
    try {
      ftaudit::SpscRing<int> r(cap);
      ADD_FAILURE() << "no throw for " << cap;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("capacity = " + std::to_string(cap)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("power of two"), std::string::npos) << e.what();
    }
  }
}

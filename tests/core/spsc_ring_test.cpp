#include "src/core/spsc_ring.hpp"

#include <gtest/gtest.h>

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

/// n items through a ring of the given capacity, produced and consumed on two threads.
std::vector<Item> pass_through(std::size_t capacity, std::uint64_t n) {
  ftaudit::SpscRing<Item> ring(capacity);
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
  consumer.join();
  return got;
}

}  // namespace

TEST(SpscRing, EveryItemArrivesOnceAndInOrderAcrossTwoThreads) {
  for (std::size_t cap : {2u, 4u, 256u}) {
    const auto got = pass_through(cap, 200000);
    ASSERT_EQ(got.size(), 200000u);
    EXPECT_EQ(first_wrong(got), got.size()) << "capacity " << cap;
  }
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

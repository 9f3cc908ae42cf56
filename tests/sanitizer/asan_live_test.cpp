// The twins of the asan preset's sanitizers (tests/CMakeLists.txt, `make asan`): a planted heap
// overflow must be reported by AddressSanitizer and a planted signed overflow by UBSan, each in
// a child process (gtest death tests), so that a build in which either is not live fails here
// instead of passing the suite unchecked.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

namespace {

int planted_heap_overflow(int i) {
  const std::unique_ptr<int[]> a(new int[4]());
  return a[static_cast<std::size_t>(i)];  // i = 4: one past the end
}

int planted_overflow(int x) {
  return x + 1;  // signed overflow at INT_MAX: undefined behaviour
}

}  // namespace

TEST(SanitizersLiveDeathTest, AddressSanitizerReportsAPlantedHeapOverflow) {
  volatile int past = 4;
  EXPECT_DEATH(
      {
        volatile int r = planted_heap_overflow(past);
        (void)r;
      },
      "AddressSanitizer: heap-buffer-overflow");
}

TEST(SanitizersLiveDeathTest, UbsanStopsAtAPlantedSignedOverflow) {
  volatile int big = std::numeric_limits<int>::max();
  EXPECT_DEATH(
      {
        volatile int r = planted_overflow(big);
        (void)r;
      },
      "signed integer overflow");
}

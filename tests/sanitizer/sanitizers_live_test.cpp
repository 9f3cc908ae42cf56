// The twins of the tsan preset's sanitizers (tests/CMakeLists.txt, `make tsan`): a planted data
// race must be reported by ThreadSanitizer and a planted signed overflow by UBSan, each in a
// child process (gtest death tests), so that a build in which either is not live fails here
// instead of passing every threaded test unchecked.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <thread>

namespace {

int g_racy = 0;  // written by two threads without synchronisation (the planted race)

void planted_race() {
  std::thread a([] {
    for (int i = 0; i < 1000; ++i) ++g_racy;
  });
  std::thread b([] {
    for (int i = 0; i < 1000; ++i) ++g_racy;
  });
  a.join();
  b.join();
}

int planted_overflow(int x) {
  return x + 1;  // signed overflow at INT_MAX: undefined behaviour
}

}  // namespace

TEST(SanitizersLiveDeathTest, ThreadSanitizerReportsAPlantedDataRace) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  // TSan exits with its exitcode (66 by default) when it has reported.
  EXPECT_EXIT(
      {
        planted_race();
        std::exit(0);
      },
      testing::ExitedWithCode(66), "ThreadSanitizer: data race");
}

TEST(SanitizersLiveDeathTest, UbsanStopsAtAPlantedSignedOverflow) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  volatile int big = std::numeric_limits<int>::max();
  EXPECT_DEATH(
      {
        volatile int r = planted_overflow(big);
        (void)r;
      },
      "signed integer overflow");
}

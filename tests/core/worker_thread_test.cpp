#include "src/core/worker_thread.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

using ftaudit::WorkerThread;

TEST(WorkerThread, AJobRunsOnAnotherThreadAndTheNextLeaseReusesIt) {
  std::thread::id first, second;
  {
    WorkerThread::Lease w;
    w->start([&] { first = std::this_thread::get_id(); });
    w->wait();
  }
  {
    WorkerThread::Lease w;
    w->start([&] { second = std::this_thread::get_id(); });
    w->wait();
  }
  EXPECT_NE(first, std::this_thread::get_id());
  EXPECT_EQ(first, second);  // the pool kept the thread
}

TEST(WorkerThread, ConcurrentLeasesGetDistinctThreadsAndEveryJobRuns) {
  std::atomic<int> runs{0};
  WorkerThread::Lease a, b;
  EXPECT_NE(a->id(), b->id());
  for (int k = 0; k < 100; ++k) {
    a->start([&] { ++runs; });
    b->start([&] { ++runs; });
    a->wait();
    b->wait();
  }
  EXPECT_EQ(runs.load(), 200);
}

TEST(WorkerThread, WaitRethrowsWhatTheJobThrew) {
  WorkerThread::Lease w;
  w->start([] { throw std::runtime_error("job failed at t = 1.5"); });
  try {
    w->wait();
    ADD_FAILURE() << "no rethrow";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job failed at t = 1.5");
  }
  w->start([] {});
  EXPECT_NO_THROW(w->wait());  // the error was handed over once
}

#pragma once
// A thread that runs one job at a time and is kept, idle, for the next one.
//   WorkerThread::Lease w;      // an idle thread of the process-wide pool, or a new one
//   w->start(job);              // job() runs on that thread
//   w->wait();                  // until job() has returned; rethrows what it threw
//   (~Lease: waits, then puts the thread back in the pool)
// Creating a thread for every run (clone, a stack mapped and faulted in) cost about 50 us,
// 3 % of a 1.7 ms closed-loop run that hands its output grid to a second thread
// (src/sim/simulate.cpp, RunOptions::threads = 2). Concurrent leases get distinct threads;
// at exit the pool stops and joins its idle threads.
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace ftaudit {

class WorkerThread {
 public:
  WorkerThread();
  ~WorkerThread();  // stops and joins the thread (after the job in hand)
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  /// Runs job on the thread; the previous job must have been waited for.
  void start(std::function<void()> job);
  /// Blocks until the job has returned; rethrows its exception, if any.
  void wait();
  std::thread::id id() const { return th_.get_id(); }

  /// An idle thread of the pool for the lease's lifetime.
  class Lease {
   public:
    Lease();
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    WorkerThread* operator->() const { return w_.get(); }

   private:
    std::unique_ptr<WorkerThread> w_;
  };

 private:
  void loop();
  std::mutex m_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool busy_ = false;  // a job was started and has not returned
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread th_;  // last: starts after the members above exist
};

}  // namespace ftaudit

#include "src/core/worker_thread.hpp"

#include <utility>
#include <vector>

namespace ftaudit {

WorkerThread::WorkerThread() : th_([this] { loop(); }) {}

WorkerThread::~WorkerThread() {
  {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [this] { return !busy_; });
    stop_ = true;
  }
  cv_.notify_all();
  th_.join();
}

void WorkerThread::start(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lk(m_);
    job_ = std::move(job);
    busy_ = true;
    error_ = nullptr;
  }
  cv_.notify_all();
}

void WorkerThread::wait() {
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [this] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerThread::loop() {
  std::unique_lock<std::mutex> lk(m_);
  for (;;) {
    cv_.wait(lk, [this] { return stop_ || busy_; });
    if (busy_) {
      std::function<void()> job = std::move(job_);
      lk.unlock();
      std::exception_ptr err;
      try {
        job();
      } catch (...) {
        err = std::current_exception();
      }
      lk.lock();
      error_ = err;
      busy_ = false;
      cv_.notify_all();
      continue;
    }
    return;  // stop_ and no job
  }
}

namespace {
struct Pool {
  std::mutex m;
  std::vector<std::unique_ptr<WorkerThread>> idle;
};
Pool& pool() {
  static Pool p;  // destroyed at exit: the idle threads are stopped and joined
  return p;
}
}  // namespace

WorkerThread::Lease::Lease() {
  Pool& p = pool();
  {
    std::lock_guard<std::mutex> lk(p.m);
    if (!p.idle.empty()) {
      w_ = std::move(p.idle.back());
      p.idle.pop_back();
    }
  }
  if (!w_) w_ = std::make_unique<WorkerThread>();
}

WorkerThread::Lease::~Lease() {
  try {
    w_->wait();
  } catch (...) {
    // the job's exception belongs to whoever called wait(); a lease ended without it drops it
  }
  Pool& p = pool();
  std::lock_guard<std::mutex> lk(p.m);
  p.idle.push_back(std::move(w_));
}

}  // namespace ftaudit

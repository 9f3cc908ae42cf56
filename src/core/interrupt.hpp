#pragma once
// SIGINT / SIGTERM as a request to stop: a sweep finishes the samples in flight,
// writes what it has and its manifest with status "interrupted", and can be resumed.
// install_interrupt_handlers() makes the first signal set the flag and restores the default
// action, so a second signal ends the process at once.
#include <atomic>
#include <csignal>

namespace ftaudit {

inline std::atomic<int>& interrupt_signal() {
  static std::atomic<int> sig{0};
  return sig;
}

/// The signal that asked to stop (SIGINT, SIGTERM), or 0.
inline int interrupt_requested() {
  return interrupt_signal().load(std::memory_order_relaxed);
}

extern "C" inline void ftaudit_on_interrupt(int sig) {
  interrupt_signal().store(sig, std::memory_order_relaxed);
  std::signal(sig, SIG_DFL);
}

inline void install_interrupt_handlers() {
  static_assert(std::atomic<int>::is_always_lock_free, "the flag must be signal-safe");
  struct sigaction sa {};
  sa.sa_handler = ftaudit_on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace ftaudit

#pragma once
// SIGINT and SIGTERM during `openpost run`, as a stop request: the first ends the flight before
// its next step (or the search before its next evaluation is used), and the run publishes what it
// has with status "interrupted"; a second ends the process at once (its unpublished files stay in
// the staging folder, which the next run removes: output/output_folder.hpp).
//
// The signals are blocked in the constructing thread, and so in every thread started after it
// (OpenMP's), and taken by a watcher thread from a signalfd.

#include <atomic>
#include <stop_token>
#include <thread>

namespace openpost::app {

class InterruptWatch {
 public:
  InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;
  InterruptWatch(InterruptWatch&&) = delete;
  InterruptWatch& operator=(InterruptWatch&&) = delete;
  ~InterruptWatch();  // stops the watcher and unblocks the signals

  [[nodiscard]] std::stop_token token() const { return stop_.get_token(); }
  // The signal that was received (SIGINT, SIGTERM); 0 when none.
  [[nodiscard]] int signal() const { return signal_.load(); }

 private:
  std::stop_source stop_;
  std::atomic<int> signal_{0};
  int signal_fd_ = -1;
  int wake_fd_ = -1;  // an eventfd the destructor writes to end the watcher
  std::thread watcher_;
};

}  // namespace openpost::app

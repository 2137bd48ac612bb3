#include "interrupt.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "console.hpp"

namespace openpost::app {

namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

InterruptWatch::InterruptWatch() {
  const sigset_t set = stop_signals();
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) throw std::runtime_error("cannot block SIGINT and SIGTERM");
  signal_fd_ = ::signalfd(-1, &set, SFD_CLOEXEC);
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC);
  if (signal_fd_ < 0 || wake_fd_ < 0)
    throw std::runtime_error(std::string("cannot watch for SIGINT and SIGTERM: ") + std::strerror(errno));
  watcher_ = std::thread([this] {
    std::array<pollfd, 2> fds{pollfd{signal_fd_, POLLIN, 0}, pollfd{wake_fd_, POLLIN, 0}};
    for (;;) {
      if (::poll(fds.data(), fds.size(), -1) < 0) continue;  // EINTR
      if ((fds[1].revents & POLLIN) != 0) return;
      signalfd_siginfo info{};
      if (::read(signal_fd_, &info, sizeof info) != static_cast<ssize_t>(sizeof info)) continue;
      const int received = static_cast<int>(info.ssi_signo);
      if (signal_.exchange(received) != 0) std::_Exit(128 + received);  // the second: at once
      say(stderr, "\nopenpost: {} received: stopping, and writing the outputs so far (send it again to stop at once)\n",
          received == SIGINT ? "SIGINT" : "SIGTERM");
      stop_.request_stop();
    }
  });
}

InterruptWatch::~InterruptWatch() {
  const std::uint64_t one = 1;
  if (::write(wake_fd_, &one, sizeof one) == static_cast<ssize_t>(sizeof one))
    watcher_.join();
  else
    watcher_.detach();  // it ends with the process
  ::close(signal_fd_);
  ::close(wake_fd_);
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace openpost::app

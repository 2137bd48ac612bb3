#pragma once
// What the command line prints to the console (standard output and error). A console that
// cannot be written, such as a standard output piped into `head`, which has closed it, is not a
// failure of the run: the line is dropped and the output files are still written (main ignores
// SIGPIPE, so the write fails instead of ending the program).

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <system_error>
#include <utility>

namespace openpost::app {

template <class... Args>
void say(std::FILE* stream, fmt::format_string<Args...> format, Args&&... args) {
  try {
    fmt::print(stream, format, std::forward<Args>(args)...);
  } catch (const std::system_error&) {
    // the console is gone; the files are what the run is for
  }
}

template <class... Args>
void say(fmt::format_string<Args...> format, Args&&... args) {
  say(stdout, format, std::forward<Args>(args)...);
}

// When a progress line of a long run is due (standard error): at most one every 2 s, counted
// from the clock's start; `final`, the run's last line, is always due.
class ProgressClock {
 public:
  [[nodiscard]] bool due(bool final = false) {
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_ < std::chrono::seconds(2)) return false;
    last_ = now;
    return true;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace openpost::app

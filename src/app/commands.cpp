#include "commands.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string_view>

namespace openpost::app {

namespace {
// Until the capability exists the command says so and exits with status 2, writing nothing.
int not_yet_available(std::string_view command, std::string_view needs) {
  fmt::print(stderr,
             "openpost {}: not yet available in this version: it needs {}.\n"
             "Nothing was read or written.\n",
             command, needs);
  return kExitDeckError;
}

// A deck that cannot be opened is a deck error (status 2), reported with the system's reason.
bool deck_is_readable(const std::string& deck_path) {
  std::ifstream in(deck_path);
  if (in) return true;
  fmt::print(stderr, "{}: error: cannot open the deck: {} [DECK_UNREADABLE]\n", deck_path,
             std::strerror(errno));
  return false;
}
}  // namespace

int run_command(const std::string& deck_path, const std::optional<std::string>& /*out_dir*/) {
  if (!deck_is_readable(deck_path)) return kExitDeckError;
  return not_yet_available("run", "the deck reader and the trajectory simulator");
}

int check_command(const std::string& deck_path) {
  if (!deck_is_readable(deck_path)) return kExitDeckError;
  return not_yet_available("check", "the deck reader and validator");
}

int vars_command(const std::optional<std::string>& /*word*/) {
  return not_yet_available("vars", "the variable dictionary");
}

}  // namespace openpost::app

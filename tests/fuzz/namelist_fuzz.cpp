// libFuzzer target for the NAMELIST reader: any bytes must read without a crash, a hang or an
// out-of-bounds access (the sanitizers check those), and every diagnostic must point into the text.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "openpost/input/namelist.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  openpost::Diagnostics diagnostics;
  const std::string path = "fuzz.deck";
  const openpost::input::NamelistFile file = openpost::input::parse_namelist(text, path, diagnostics);
  for (const auto& d : diagnostics.items()) {
    if (d.loc.line == 0 || d.loc.column == 0 || d.loc.line > size + 1 || d.message.empty()) __builtin_trap();
  }
  for (const auto& group : file.groups) {
    for (const auto& assignment : group.assignments) {
      if (assignment.values.empty() || assignment.name.empty()) __builtin_trap();
    }
  }
  return 0;
}

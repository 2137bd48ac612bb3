// libFuzzer target for the whole check (`openpost check`): any bytes are read, bound to the
// schema, validated and turned into flight settings without a crash, a hang or an out-of-bounds
// access (the sanitizers check those), with the invariants of check_deck.hpp.

#include <cstddef>
#include <cstdint>

#include "check_deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)openpost::fuzz::check_deck(data, size);
  return 0;
}

#pragma once
// Deck names are ASCII case-insensitive (DECK.md section 1); the planet domain's name lookups
// compare them this way. Private to the planet library.

#include <algorithm>
#include <string_view>

namespace openpost::planet::detail {

constexpr char ascii_upper(char c) {
  return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}

constexpr bool equal_ignoring_ascii_case(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](char x, char y) { return ascii_upper(x) == ascii_upper(y); });
}

}  // namespace openpost::planet::detail

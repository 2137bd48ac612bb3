#pragma once
// ASCII case folding for names: decks are case-insensitive, the program stores upper case.

#include <string>
#include <string_view>

namespace openpost {

[[nodiscard]] char to_upper_ascii(char c);
[[nodiscard]] std::string to_upper(std::string_view text);
[[nodiscard]] bool equal_ignoring_case(std::string_view a, std::string_view b);

}  // namespace openpost

#pragma once
// ASCII case folding for names: decks are case-insensitive, the program stores upper case. And
// UTF-8 validity: text a deck gives must be UTF-8, which the outputs (JSON) are written in.

#include <cstddef>
#include <string>
#include <string_view>

namespace openpost {

[[nodiscard]] char to_upper_ascii(char c);
[[nodiscard]] std::string to_upper(std::string_view text);
[[nodiscard]] bool equal_ignoring_case(std::string_view a, std::string_view b);

// The length (1 to 4) of the UTF-8 sequence `text` starts with; 0 when its first byte begins no
// valid one there (a lone continuation byte, an overlong form, a surrogate, a code point above
// U+10FFFF, a sequence cut short) or `text` is empty.
[[nodiscard]] std::size_t utf8_sequence_length(std::string_view text);

// The offset of the first byte of `text` that is not part of valid UTF-8; npos when all is.
[[nodiscard]] std::size_t first_invalid_utf8(std::string_view text);

}  // namespace openpost

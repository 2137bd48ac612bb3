#pragma once
// The lexer of the NAMELIST reader (private to src/input). It knows whether it is inside a group
// (an opener enters one, a terminator leaves it), because the two places are read differently:
// outside a group, everything up to the next opener that is not blank or a comment is one run of
// stray text. Malformed words become `error` tokens, which the parser reports with their context.

#include <cstddef>
#include <string_view>
#include <vector>

#include "openpost/core/diagnostic.hpp"

namespace openpost::input::detail {

enum class TokenKind {
  open,       // `$NAME` or `&NAME`; `text` is the whole opener
  close,      // `$END`, `&END`, `$` or `/`
  name,       // an identifier, as written
  number,     // `number` and `is_real` are set
  string,     // `text` is the string as written, quotes included
  logical,    // `.TRUE.`, `.FALSE.`, `.T.` or `.F.`; `logical` is set (bare T and F are names)
  repeat,     // `N*` directly followed by a value; `count` is set
  lparen,
  rparen,
  comma,
  equals,
  star,       // a `*` that does not follow a count
  stray_text, // a run of text outside a group
  stray_end,  // a run of text outside a group that starts with a terminator
  error,      // a malformed word: `error` says which, `reason` why
  end_of_file,
};

struct Token {
  TokenKind kind = TokenKind::end_of_file;
  std::string_view text;  // as written (for stray text: its first line)
  std::size_t line = 1;
  std::size_t column = 1;
  double number = 0.0;
  bool is_real = false;
  bool logical = false;
  std::size_t count = 0;
  const MessageSpec* error = nullptr;
  std::string_view expected;  // for `error`: the diagnostic's "expected:" text
  std::string_view reason;    // for `error`: the second argument of the format, if it has one
};

// The tokens of `text`, always ending with one `end_of_file` token. Linear in the size of `text`.
[[nodiscard]] std::vector<Token> lex_namelist(std::string_view text);

}  // namespace openpost::input::detail

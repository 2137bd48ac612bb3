#pragma once
// The lexer of the NAMELIST reader (private to src/input). It knows whether it is inside a group
// (an opener enters one, a terminator leaves it), because the two places are read differently:
// outside a group, everything up to the next opener that is not blank or a comment is one run of
// stray text. Malformed words become `error` tokens, which the parser reports with their context.

#include <cstddef>
#include <string_view>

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

// Reads `text` one token at a time; after the end, every call gives an `end_of_file` token.
// Tokens refer to `text`, which must outlive them. Linear in the size of `text`.
class Lexer {
 public:
  explicit Lexer(std::string_view text);
  [[nodiscard]] Token next();

 private:
  char at(std::size_t k) const;
  void step();
  void step(std::size_t n);
  Token start(TokenKind kind) const;
  Token emit(Token t, std::size_t n);
  Token error(Token t, std::size_t n, const MessageSpec& spec, std::string_view expected,
              std::string_view reason = {});
  void skip_comment();
  std::size_t name_length(std::size_t from) const;
  std::size_t opener_length(std::size_t k) const;
  std::size_t terminator_length(std::size_t k) const;
  Token lex_stray_text();
  Token lex_in_group(char c);
  Token lex_string(char quote);
  Token lex_word();
  Token lex_logical(std::string_view word);
  Token lex_repeat(std::string_view word);
  Token lex_number(std::string_view word);

  std::string_view s_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
  bool in_group_ = false;
};

}  // namespace openpost::input::detail

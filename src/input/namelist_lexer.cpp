#include "namelist_lexer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "openpost/core/text.hpp"
#include "openpost/input/syntax_messages.hpp"

namespace openpost::input::detail {

namespace {

bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_char(char c) { return is_letter(c) || is_digit(c) || c == '_'; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
char upper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }

// Characters that end a word: blanks, line ends and the punctuation of the syntax.
bool is_delimiter(char c) {
  switch (c) {
    case ' ': case '\t': case '\r': case '\n': case ',': case '=': case '(': case ')':
    case '*': case '/': case '!': case '\'': case '"': case '$': case '&':
      return true;
    default:
      return false;
  }
}

// Characters that may appear in a word without making it a bad character.
bool is_word_char(char c) { return is_name_char(c) || c == '.' || c == '+' || c == '-'; }

bool equals_upper(std::string_view word, std::string_view upper_text) {
  if (word.size() != upper_text.size()) return false;
  for (std::size_t k = 0; k < word.size(); ++k) {
    if (upper(word[k]) != upper_text[k]) return false;
  }
  return true;
}

// Integers above 2^53 cannot all be held exactly in the double of Value::number.
constexpr double kLargestExactInteger = 9007199254740992.0;

}  // namespace

Lexer::Lexer(std::string_view text) : s_(text) {
  if (s_.substr(0, 3) == "\xEF\xBB\xBF") s_.remove_prefix(3);  // a UTF-8 byte-order mark
}

Token Lexer::next() {
  while (i_ < s_.size()) {
    const char c = s_[i_];
    if (is_blank(c) || c == '\n') {
      step();
    } else if (c == '!') {
      skip_comment();
    } else if (opener_length(i_) > 0) {
      in_group_ = true;
      return emit(start(TokenKind::open), opener_length(i_));
    } else if (!in_group_) {
      return lex_stray_text();
    } else {
      return lex_in_group(c);
    }
  }
  return start(TokenKind::end_of_file);
}

char Lexer::at(std::size_t k) const { return k < s_.size() ? s_[k] : '\0'; }

// Moves past one byte. Columns count characters: UTF-8 continuation bytes add none.
void Lexer::step() {
  const auto byte = static_cast<unsigned char>(s_[i_++]);
  if (byte == '\n') {
    ++line_;
    column_ = 1;
  } else if ((byte & 0xC0U) != 0x80U) {
    ++column_;
  }
}

void Lexer::step(std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) step();
}

Token Lexer::start(TokenKind kind) const {
  Token t;
  t.kind = kind;
  t.line = line_;
  t.column = column_;
  return t;
}

// Consumes `n` bytes as the token's text.
Token Lexer::emit(Token t, std::size_t n) {
  t.text = s_.substr(i_, n);
  step(n);
  return t;
}

Token Lexer::error(Token t, std::size_t n, const MessageSpec& spec, std::string_view expected,
                   std::string_view reason) {
  t.kind = TokenKind::error;
  t.error = &spec;
  t.expected = expected;
  t.reason = reason;
  return emit(t, n);
}

void Lexer::skip_comment() {
  while (i_ < s_.size() && s_[i_] != '\n') step();
}

std::size_t Lexer::name_length(std::size_t from) const {
  std::size_t n = 0;
  while (from + n < s_.size() && is_name_char(s_[from + n])) ++n;
  return n;
}

// The length of `$NAME` / `&NAME` at `k` when it opens a group (NAME is not END), else 0.
std::size_t Lexer::opener_length(std::size_t k) const {
  if ((s_[k] != '$' && s_[k] != '&') || !is_letter(at(k + 1))) return 0;
  const std::size_t n = name_length(k + 1);
  return equals_upper(s_.substr(k + 1, n), "END") ? 0 : n + 1;
}

// The length of a terminator at `k` (`$END`, `&END`, `$` or `/`), else 0.
std::size_t Lexer::terminator_length(std::size_t k) const {
  const char c = s_[k];
  if (c == '/') return 1;
  if (c != '$' && c != '&') return 0;
  if (equals_upper(s_.substr(k + 1, name_length(k + 1)), "END")) return 4;
  return c == '$' && !is_letter(at(k + 1)) ? 1 : 0;
}

// Everything up to the next opener (comments skipped) is one run; its token shows the first line.
Token Lexer::lex_stray_text() {
  Token t = start(terminator_length(i_) > 0 ? TokenKind::stray_end : TokenKind::stray_text);
  const std::size_t first = i_;
  std::size_t first_line_end = s_.size();
  while (i_ < s_.size() && opener_length(i_) == 0) {
    if (s_[i_] == '\n' || s_[i_] == '!') first_line_end = std::min(first_line_end, i_);
    if (s_[i_] == '!') {
      skip_comment();
    } else {
      step();
    }
  }
  std::string_view first_line = s_.substr(first, std::min(first_line_end, i_) - first);
  while (!first_line.empty() && is_blank(first_line.back())) first_line.remove_suffix(1);
  t.text = first_line;
  return t;
}

Token Lexer::lex_in_group(char c) {
  if (const std::size_t n = terminator_length(i_); n > 0) {
    in_group_ = false;
    return emit(start(TokenKind::close), n);
  }
  switch (c) {
    case ',': return emit(start(TokenKind::comma), 1);
    case '=': return emit(start(TokenKind::equals), 1);
    case '(': return emit(start(TokenKind::lparen), 1);
    case ')': return emit(start(TokenKind::rparen), 1);
    case '*': return emit(start(TokenKind::star), 1);
    case '\'': case '"': return lex_string(c);
    case '&': return error(start(TokenKind::error), 1, kSyntaxBadCharacter, kSyntaxBadCharacterExpected);
    default: return lex_word();
  }
}

Token Lexer::lex_string(char quote) {
  std::size_t n = 1;
  while (i_ + n < s_.size() && s_[i_ + n] != '\n') {
    if (s_[i_ + n] == quote) {
      if (at(i_ + n + 1) != quote) return emit(start(TokenKind::string), n + 1);
      ++n;  // a doubled quote
    }
    ++n;
  }
  while (n > 1 && s_[i_ + n - 1] == '\r') --n;
  return error(start(TokenKind::error), n, kSyntaxUnterminatedString, kSyntaxUnterminatedStringExpected);
}

Token Lexer::lex_word() {
  std::size_t n = 0;
  while (i_ + n < s_.size() && !is_delimiter(s_[i_ + n])) ++n;
  const std::string_view word = s_.substr(i_, n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!is_word_char(word[k])) {
      step(k);  // the token is the bad character itself, so that its column is exact
      // The character, or a byte that is not UTF-8 on its own.
      const Token t = error(start(TokenKind::error), std::max<std::size_t>(utf8_sequence_length(s_.substr(i_)), 1),
                            kSyntaxBadCharacter, kSyntaxBadCharacterExpected);
      while (i_ < s_.size() && !is_delimiter(s_[i_])) step();
      return t;
    }
  }
  const char first = word[0];
  if (is_letter(first) && name_length(i_) == n) return emit(start(TokenKind::name), n);
  if (is_letter(first) || first == '_') {
    return error(start(TokenKind::error), n, kSyntaxBadName, kSyntaxBadNameExpected);
  }
  if (first == '.' && is_letter(at(i_ + 1))) return lex_logical(word);
  if (at(i_ + n) == '*') return lex_repeat(word);
  return lex_number(word);
}

Token Lexer::lex_logical(std::string_view word) {
  Token t = start(TokenKind::logical);
  if (equals_upper(word, ".TRUE.") || equals_upper(word, ".T.")) {
    t.logical = true;
  } else if (!equals_upper(word, ".FALSE.") && !equals_upper(word, ".F.")) {
    return error(t, word.size(), kSyntaxBadLogical, kSyntaxBadLogicalExpected);
  }
  return emit(t, word.size());
}

// `N*` followed by a value: N must be a positive integer and the value must follow at once.
Token Lexer::lex_repeat(std::string_view word) {
  Token t = start(TokenKind::repeat);
  const std::size_t n = word.size() + 1;
  std::size_t count = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), count);
  if (ec != std::errc{} || end != word.data() + word.size() || count == 0) {
    return error(t, n, kSyntaxBadRepeat, kSyntaxBadRepeatExpected,
                 ec == std::errc::result_out_of_range ? "the count is too large"
                                                      : "the count must be a positive integer");
  }
  const char after = at(i_ + n);
  if (i_ + n >= s_.size() || is_blank(after) || after == '\n' || after == '!') {
    return error(t, n, kSyntaxBadRepeat, kSyntaxBadRepeatExpected, "no value follows the '*'");
  }
  t.count = count;
  return emit(t, n);
}

// [+-] (digits [. [digits]] | . digits) [(E|e|D|d) [+-] digits]
Token Lexer::lex_number(std::string_view word) {
  Token t = start(TokenKind::number);
  std::size_t k = 0;
  const auto digits = [&] {
    const std::size_t from = k;
    while (k < word.size() && is_digit(word[k])) ++k;
    return k - from;
  };
  if (word[k] == '+' || word[k] == '-') ++k;
  std::size_t mantissa_digits = digits();
  if (k < word.size() && word[k] == '.') {
    ++k;
    t.is_real = true;
    mantissa_digits += digits();
  }
  bool ok = mantissa_digits > 0;
  if (ok && k < word.size() && (upper(word[k]) == 'E' || upper(word[k]) == 'D')) {
    ++k;
    t.is_real = true;
    if (k < word.size() && (word[k] == '+' || word[k] == '-')) ++k;
    ok = digits() > 0;
  }
  if (!ok || k != word.size()) {
    return error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected, "is not a valid number");
  }
  std::string buffer(word.substr(word[0] == '+' ? 1 : 0));
  for (char& c : buffer) {
    if (c == 'D' || c == 'd') c = 'E';
  }
  const auto [end, ec] = std::from_chars(buffer.data(), buffer.data() + buffer.size(), t.number);
  if (ec == std::errc::result_out_of_range) {
    return error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected,
                 "is outside the range of a double");
  }
  if (ec != std::errc{} || end != buffer.data() + buffer.size()) {
    return error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected, "is not a valid number");
  }
  if (!t.is_real && std::fabs(t.number) > kLargestExactInteger) {
    return error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected,
                 "is an integer too large to hold exactly (above 2**53); write it as a real");
  }
  if (!t.is_real) t.number += 0.0;  // -0 is the integer 0
  return emit(t, word.size());
}

}  // namespace openpost::input::detail

#include "namelist_lexer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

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

class Lexer {
 public:
  explicit Lexer(std::string_view text) : s_(text) {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") s_.remove_prefix(3);  // a UTF-8 byte-order mark
  }

  std::vector<Token> run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (is_blank(c) || c == '\n') {
        step();
      } else if (c == '!') {
        skip_comment();
      } else if (opener_length(i_) > 0) {
        lex_opener();
      } else if (!in_group_) {
        lex_stray_text();
      } else {
        lex_in_group(c);
      }
    }
    out_.push_back(start(TokenKind::end_of_file));
    return std::move(out_);
  }

 private:
  char at(std::size_t k) const { return k < s_.size() ? s_[k] : '\0'; }

  // Moves past one byte. Columns count characters: UTF-8 continuation bytes add none.
  void step() {
    const auto byte = static_cast<unsigned char>(s_[i_++]);
    if (byte == '\n') {
      ++line_;
      column_ = 1;
    } else if ((byte & 0xC0U) != 0x80U) {
      ++column_;
    }
  }
  void step(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) step();
  }

  Token start(TokenKind kind) const {
    Token t;
    t.kind = kind;
    t.line = line_;
    t.column = column_;
    return t;
  }
  // Consumes `n` bytes as the token's text and stores the token.
  void emit(Token t, std::size_t n) {
    t.text = s_.substr(i_, n);
    step(n);
    out_.push_back(t);
  }

  void skip_comment() {
    while (i_ < s_.size() && s_[i_] != '\n') step();
  }

  std::size_t name_length(std::size_t from) const {
    std::size_t n = 0;
    while (from + n < s_.size() && is_name_char(s_[from + n])) ++n;
    return n;
  }

  // The length of `$NAME` / `&NAME` at `k` when it opens a group (NAME is not END), else 0.
  std::size_t opener_length(std::size_t k) const {
    if ((s_[k] != '$' && s_[k] != '&') || !is_letter(at(k + 1))) return 0;
    const std::size_t n = name_length(k + 1);
    return equals_upper(s_.substr(k + 1, n), "END") ? 0 : n + 1;
  }

  // The length of a terminator at `k` (`$END`, `&END`, `$` or `/`), else 0.
  std::size_t terminator_length(std::size_t k) const {
    const char c = s_[k];
    if (c == '/') return 1;
    if (c != '$' && c != '&') return 0;
    if (equals_upper(s_.substr(k + 1, name_length(k + 1)), "END")) return 4;
    return c == '$' && !is_letter(at(k + 1)) ? 1 : 0;
  }

  // The length of the UTF-8 sequence at `k` when it is a valid one of 2 to 4 bytes, else 1.
  std::size_t utf8_length(std::size_t k) const {
    const auto lead = static_cast<unsigned char>(s_[k]);
    std::size_t n = 1;
    if (lead >= 0xC2 && lead <= 0xDF) n = 2;
    if (lead >= 0xE0 && lead <= 0xEF) n = 3;
    if (lead >= 0xF0 && lead <= 0xF4) n = 4;
    if (k + n > s_.size()) return 1;
    for (std::size_t j = 1; j < n; ++j) {
      if ((static_cast<unsigned char>(s_[k + j]) & 0xC0U) != 0x80U) return 1;
    }
    return n;
  }

  void lex_opener() {
    emit(start(TokenKind::open), opener_length(i_));
    in_group_ = true;
  }

  // Everything up to the next opener (comments skipped) is one run; its token shows the first line.
  void lex_stray_text() {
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
    out_.push_back(t);
  }

  void lex_in_group(char c) {
    if (const std::size_t n = terminator_length(i_); n > 0) {
      emit(start(TokenKind::close), n);
      in_group_ = false;
      return;
    }
    switch (c) {
      case ',': emit(start(TokenKind::comma), 1); return;
      case '=': emit(start(TokenKind::equals), 1); return;
      case '(': emit(start(TokenKind::lparen), 1); return;
      case ')': emit(start(TokenKind::rparen), 1); return;
      case '*': emit(start(TokenKind::star), 1); return;
      case '\'': case '"': lex_string(c); return;
      case '&': error(start(TokenKind::error), 1, kSyntaxBadCharacter, kSyntaxBadCharacterExpected); return;
      default: lex_word(); return;
    }
  }

  void error(Token t, std::size_t n, const MessageSpec& spec, std::string_view expected,
             std::string_view reason = {}) {
    t.kind = TokenKind::error;
    t.error = &spec;
    t.expected = expected;
    t.reason = reason;
    emit(t, n);
  }

  void lex_string(char quote) {
    std::size_t n = 1;
    while (i_ + n < s_.size() && s_[i_ + n] != '\n') {
      if (s_[i_ + n] == quote) {
        if (at(i_ + n + 1) != quote) {
          emit(start(TokenKind::string), n + 1);
          return;
        }
        ++n;  // a doubled quote
      }
      ++n;
    }
    while (n > 1 && s_[i_ + n - 1] == '\r') --n;
    error(start(TokenKind::error), n, kSyntaxUnterminatedString, kSyntaxUnterminatedStringExpected);
  }

  void lex_word() {
    std::size_t n = 0;
    while (i_ + n < s_.size() && !is_delimiter(s_[i_ + n])) ++n;
    const std::string_view word = s_.substr(i_, n);
    for (std::size_t k = 0; k < n; ++k) {
      if (!is_word_char(word[k])) {
        step(k);  // the token is the bad character itself, so that its column is exact
        error(start(TokenKind::error), utf8_length(i_), kSyntaxBadCharacter, kSyntaxBadCharacterExpected);
        while (i_ < s_.size() && !is_delimiter(s_[i_])) step();
        return;
      }
    }
    const char first = word[0];
    if (is_letter(first)) {
      if (name_length(i_) == n) {
        emit(start(TokenKind::name), n);
      } else {
        error(start(TokenKind::error), n, kSyntaxBadName, kSyntaxBadNameExpected);
      }
    } else if (first == '.' && is_letter(at(i_ + 1))) {
      lex_logical(word);
    } else if (first == '_') {
      error(start(TokenKind::error), n, kSyntaxBadName, kSyntaxBadNameExpected);
    } else if (at(i_ + n) == '*') {
      lex_repeat(word);
    } else {
      lex_number(word);
    }
  }

  void lex_logical(std::string_view word) {
    Token t = start(TokenKind::logical);
    if (equals_upper(word, ".TRUE.") || equals_upper(word, ".T.")) {
      t.logical = true;
    } else if (!equals_upper(word, ".FALSE.") && !equals_upper(word, ".F.")) {
      error(t, word.size(), kSyntaxBadLogical, kSyntaxBadLogicalExpected);
      return;
    }
    emit(t, word.size());
  }

  // `N*` followed by a value: N must be a positive integer and the value must follow at once.
  void lex_repeat(std::string_view word) {
    Token t = start(TokenKind::repeat);
    const std::size_t n = word.size() + 1;
    std::size_t count = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), count);
    if (ec != std::errc{} || end != word.data() + word.size() || count == 0) {
      error(t, n, kSyntaxBadRepeat, kSyntaxBadRepeatExpected,
            ec == std::errc::result_out_of_range ? "the count is too large"
                                                 : "the count must be a positive integer");
      return;
    }
    const char after = at(i_ + n);
    if (i_ + n >= s_.size() || is_blank(after) || after == '\n' || after == '!') {
      error(t, n, kSyntaxBadRepeat, kSyntaxBadRepeatExpected, "no value follows the '*'");
      return;
    }
    t.count = count;
    emit(t, n);
  }

  // [+-] (digits [. [digits]] | . digits) [(E|e|D|d) [+-] digits]
  void lex_number(std::string_view word) {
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
      error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected, "is not a valid number");
      return;
    }
    std::string buffer(word.substr(word[0] == '+' ? 1 : 0));
    for (char& c : buffer) {
      if (c == 'D' || c == 'd') c = 'E';
    }
    const auto [end, ec] = std::from_chars(buffer.data(), buffer.data() + buffer.size(), t.number);
    if (ec == std::errc::result_out_of_range) {
      error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected,
            "is outside the range of a double");
      return;
    }
    if (ec != std::errc{} || end != buffer.data() + buffer.size()) {
      error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected, "is not a valid number");
      return;
    }
    if (!t.is_real && std::fabs(t.number) > kLargestExactInteger) {
      error(t, word.size(), kSyntaxBadNumber, kSyntaxBadNumberExpected,
            "is an integer too large to hold exactly (above 2**53); write it as a real");
      return;
    }
    if (!t.is_real) t.number += 0.0;  // -0 is the integer 0
    emit(t, word.size());
  }

  std::string_view s_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
  bool in_group_ = false;
  std::vector<Token> out_;
};

}  // namespace

std::vector<Token> lex_namelist(std::string_view text) { return Lexer(text).run(); }

}  // namespace openpost::input::detail

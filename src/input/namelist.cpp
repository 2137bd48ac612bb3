#include "openpost/input/namelist.hpp"

#include <cstdint>
#include <utility>

#include <fmt/format.h>

#include "namelist_lexer.hpp"
#include "openpost/core/text.hpp"
#include "openpost/input/deck_messages.hpp"
#include "openpost/input/syntax_messages.hpp"

namespace openpost::input {

namespace {

using detail::Token;
using detail::TokenKind;

// Text quoted in a message: at most this many characters, then "...".
constexpr std::size_t kShownLength = 40;

bool printable(char c) { return c >= ' ' && c <= '~'; }

// `text` for a message: shortened, and bytes that are not printable ASCII written as \xHH.
std::string shown(std::string_view text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (k == kShownLength) {
      out += "...";
      break;
    }
    if (printable(text[k])) {
      out += text[k];
    } else {
      out += fmt::format("\\x{:02X}", static_cast<unsigned char>(text[k]));
    }
  }
  return out;
}

std::string upper_cased(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

// What was found, for the "found ..." of a message.
std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::end_of_file: return "the end of the file";
    case TokenKind::close: return fmt::format("the end of the group '{}'", t.text);
    case TokenKind::open: return fmt::format("the start of group '{}'", shown(t.text));
    case TokenKind::string: return shown(t.text);
    default: return fmt::format("'{}'", shown(t.text));
  }
}

// A bad character for a message: 'c', U+XXXX, 'c' (U+XXXX), or the byte if it is not UTF-8.
std::string character_shown(std::string_view utf8) {
  const auto lead = static_cast<unsigned char>(utf8.front());
  if (lead < 0x80U) return printable(utf8.front()) ? fmt::format("'{}'", utf8) : fmt::format("U+{:04X}", lead);
  if (utf8.size() == 1) return fmt::format("0x{:02X} (a byte that is not UTF-8)", lead);
  std::uint32_t code = lead & (0x7FU >> utf8.size());
  for (const char c : utf8.substr(1)) code = (code << 6U) | (static_cast<unsigned char>(c) & 0x3FU);
  return code > 0xA0U ? fmt::format("'{}' (U+{:04X})", utf8, code) : fmt::format("U+{:04X}", code);
}

// The first argument of a lexer error's message.
std::string error_subject(const Token& t) {
  return t.error == &kSyntaxBadCharacter ? character_shown(t.text) : shown(t.text);
}

// A string as written, quotes included, to its value: quotes removed, doubled quotes undone.
std::string unquote(std::string_view raw) {
  const char quote = raw.front();
  std::string out;
  for (std::size_t k = 1; k + 1 < raw.size(); ++k) {
    out += raw[k];
    if (raw[k] == quote) ++k;  // inside, a quote is always doubled
  }
  return out;
}

// The stray terminator at the start of a run of text outside a group.
std::string_view leading_terminator(std::string_view text) {
  const bool spelled = text.size() >= 4 && text[0] != '/' && upper_cased(text.substr(1, 3)) == "END";
  return text.substr(0, spelled ? 4 : 1);
}

std::string group_path(const Group& g) { return "$" + g.name; }

std::string assignment_path(const Group& g, const Assignment& a) {
  std::string path = fmt::format("${} / {}", g.name, a.name);
  if (!a.indices.empty()) path += fmt::format("({})", fmt::join(a.indices, ","));
  return path;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& path, Diagnostics& out)
      : lexer_(text), current_(lexer_.next()), after_(lexer_.next()), path_(path), out_(out) {}

  NamelistFile run() {
    NamelistFile file;
    file.path = path_;
    while (peek().kind != TokenKind::end_of_file) {
      const Token t = take();
      if (t.kind == TokenKind::open && file.groups.size() == kMaxGroups) {
        out_.add(diagnostic(t, messages::kDeckTooManyGroups,
                            fmt::format("at most {} groups ($GENDAT, $TABLE, $SEARCH, $MONTE)", kMaxGroups),
                            "$" + upper_cased(t.text.substr(1)), kMaxGroups, upper_cased(t.text.substr(1))));
        return file;
      }
      if (t.kind == TokenKind::open) {
        file.groups.push_back(parse_group(t));
      } else if (t.kind == TokenKind::stray_end) {
        out_.add(diagnostic(t, kSyntaxEndOutsideGroup, kSyntaxEndOutsideGroupExpected, "",
                            fmt::format("'{}'", leading_terminator(t.text))));
      } else {
        out_.add(diagnostic(t, kSyntaxTextOutsideGroup, kSyntaxTextOutsideGroupExpected, "",
                            fmt::format("'{}'", shown(t.text))));
      }
    }
    return file;
  }

 private:
  // The current token (ahead = 0) or the one after it (ahead = 1), valid until the next take().
  const Token& peek(std::size_t ahead = 0) const { return ahead == 0 ? current_ : after_; }
  // The current token; moves to the next one.
  Token take() {
    Token t = current_;
    current_ = after_;
    after_ = lexer_.next();
    return t;
  }

  SourceLoc loc(const Token& t) const { return SourceLoc{path_, t.line, t.column}; }

  template <typename... Args>
  Diagnostic diagnostic(const Token& at, const MessageSpec& spec, std::string_view expected,
                        std::string key_path, Args&&... args) const {
    Diagnostic d = make_diagnostic(spec, std::forward<Args>(args)...);
    d.loc = loc(at);
    d.key_path = std::move(key_path);
    d.expected = std::string(expected);
    return d;
  }
  void report_lexer_error(const Token& t, std::string key_path) {
    out_.add(diagnostic(t, *t.error, t.expected, std::move(key_path), error_subject(t), t.reason));
  }

  // A name (or a malformed one) followed by `=` or `(`.
  bool at_assignment_start() const {
    const TokenKind k = peek().kind;
    const TokenKind after = peek(1).kind;
    return (k == TokenKind::name || k == TokenKind::error) &&
           (after == TokenKind::equals || after == TokenKind::lparen);
  }
  bool at_group_boundary() const {
    const TokenKind k = peek().kind;
    return k == TokenKind::close || k == TokenKind::open || k == TokenKind::end_of_file;
  }
  bool at_values_end() const { return at_group_boundary() || at_assignment_start(); }

  // Recovery after an error in an assignment: on to the next assignment or group boundary.
  void skip_to_assignment() {
    while (!at_values_end()) take();
  }
  // Recovery after a bad value: on to the next comma, assignment or group boundary.
  void skip_to_next_value() {
    while (peek().kind != TokenKind::comma && !at_values_end()) take();
  }

  Group parse_group(const Token& opener) {
    Group g;
    g.name = upper_cased(opener.text.substr(1));
    g.loc = loc(opener);
    for (;;) {
      const Token& t = peek();
      switch (t.kind) {
        case TokenKind::close:
          g.end_loc = loc(take());
          return g;
        case TokenKind::open:
          out_.add(diagnostic(t, kSyntaxGroupInsideGroup, kSyntaxGroupInsideGroupExpected,
                              group_path(g), upper_cased(t.text.substr(1)), g.name, g.loc.line));
          return g;
        case TokenKind::end_of_file:
          out_.add(diagnostic(opener, kSyntaxUnterminatedGroup, kSyntaxUnterminatedGroupExpected,
                              group_path(g), g.name));
          return g;
        case TokenKind::name:
          parse_assignment(g);
          break;
        case TokenKind::error:
          report_lexer_error(take(), group_path(g));
          skip_to_assignment();
          break;
        default:
          out_.add(diagnostic(t, kSyntaxExpectedName, kSyntaxExpectedNameExpected, group_path(g),
                              describe(t)));
          take();
          skip_to_assignment();
          break;
      }
    }
  }

  void parse_assignment(Group& g) {
    const Token name = take();
    Assignment a;
    a.name = upper_cased(name.text);
    a.loc = loc(name);
    if (peek().kind == TokenKind::lparen && !parse_subscripts(g, a)) {
      skip_to_assignment();
      return;
    }
    if (peek().kind != TokenKind::equals) {
      out_.add(diagnostic(peek(), kSyntaxExpectedEquals, kSyntaxExpectedEqualsExpected,
                          assignment_path(g, a), a.name, describe(peek())));
      skip_to_assignment();
      return;
    }
    take();
    if (parse_values(g, a)) g.assignments.push_back(std::move(a));
  }

  // `(i)` or `(i,j,...)`: positive integers. On an error the bad token is left unread.
  bool parse_subscripts(const Group& g, Assignment& a) {
    take();
    for (;;) {
      const Token& t = peek();
      if (t.kind != TokenKind::number || t.is_real || t.number < 1.0) {
        out_.add(diagnostic(t, kSyntaxBadSubscript, kSyntaxBadSubscriptExpected,
                            fmt::format("${} / {}", g.name, a.name), a.name, describe(t)));
        return false;
      }
      a.indices.push_back(static_cast<std::size_t>(take().number));
      const Token& separator = peek();
      if (separator.kind == TokenKind::rparen) {
        take();
        return true;
      }
      if (separator.kind != TokenKind::comma) {
        out_.add(diagnostic(separator, kSyntaxBadSubscript, kSyntaxBadSubscriptExpected,
                            fmt::format("${} / {}", g.name, a.name), a.name, describe(separator)));
        return false;
      }
      take();
    }
  }

  // The values after `=`. False when any of them is bad: the assignment is then dropped, so
  // that no later element shifts into the place of a bad one.
  bool parse_values(const Group& g, Assignment& a) {
    enum class After { equals, comma, value };
    After after = After::equals;
    bool ok = true;
    for (;;) {
      const Token& t = peek();
      if (t.kind == TokenKind::comma) {
        if (after != After::value) {
          out_.add(diagnostic(t, kSyntaxEmptyValue, kSyntaxEmptyValueExpected,
                              assignment_path(g, a), a.name));
          ok = false;
        }
        after = After::comma;
        take();
      } else if (at_values_end()) {
        if (after == After::equals) {
          out_.add(diagnostic(t, kSyntaxExpectedValue, kSyntaxExpectedValueExpected,
                              assignment_path(g, a), a.name, describe(t)));
          ok = false;
        }
        return ok;
      } else {
        ok = parse_value(g, a) && ok;
        after = After::value;
      }
    }
  }

  // After a repeat count: a value, possibly a malformed one, or a bare word (reported as such).
  bool at_value() const {
    const TokenKind k = peek().kind;
    return k == TokenKind::number || k == TokenKind::string || k == TokenKind::logical ||
           k == TokenKind::error || (k == TokenKind::name && !at_assignment_start());
  }

  bool at_literal() const {
    const TokenKind k = peek().kind;
    return k == TokenKind::number || k == TokenKind::string || k == TokenKind::logical ||
           k == TokenKind::repeat;
  }

  // Whether a string is UTF-8 text, as the names and text of the outputs must be; if not, reports
  // its first byte that is not, at that byte's column.
  bool utf8_string(const Group& g, const Assignment& a, const Token& t) {
    const std::size_t bad = first_invalid_utf8(t.text);
    if (bad == std::string_view::npos) return true;
    Token at = t;
    for (std::size_t k = 0; k < bad; ++k)  // columns count characters, as the lexer's do
      if ((static_cast<unsigned char>(t.text[k]) & 0xC0U) != 0x80U) ++at.column;
    out_.add(diagnostic(at, kSyntaxStringNotUtf8, kSyntaxStringNotUtf8Expected, assignment_path(g, a), shown(t.text),
                        static_cast<unsigned char>(t.text[bad])));
    return false;
  }

  // One value, with its repeat count if any. Reads at least one token.
  bool parse_value(const Group& g, Assignment& a) {
    const Token first = peek();
    Value v;
    v.loc = loc(first);
    if (first.kind == TokenKind::repeat) {
      take();
      if (!at_value()) {
        out_.add(diagnostic(first, kSyntaxBadRepeat, kSyntaxBadRepeatExpected, assignment_path(g, a),
                            shown(first.text), "no value follows the '*'"));
        return false;
      }
      v.repeat = first.count;
    }
    const Token t = take();
    switch (t.kind) {
      case TokenKind::number:
        v.kind = t.is_real ? Value::Kind::real : Value::Kind::integer;
        v.number = t.number;
        break;
      case TokenKind::string:
        if (!utf8_string(g, a, t)) return false;
        v.kind = Value::Kind::string;
        v.text = unquote(t.text);
        break;
      case TokenKind::logical:
        v.kind = Value::Kind::logical;
        v.logical = t.logical;
        break;
      case TokenKind::error:
        report_lexer_error(t, assignment_path(g, a));
        return false;
      default: {
        const std::string word = upper_cased(t.text);
        if (t.kind == TokenKind::name && (word == "T" || word == "F")) {
          v.kind = Value::Kind::logical;
          v.logical = word == "T";
          break;
        }
        Diagnostic d = diagnostic(t, kSyntaxExpectedValue, kSyntaxExpectedValueExpected,
                                  assignment_path(g, a), a.name, describe(t));
        if (t.kind == TokenKind::star) {
          d.suggestion = "a repeat count is written without blanks: 3*0.0";
        } else if (word == "TRUE" || word == "FALSE") {
          d.suggestion = fmt::format("a logical is written with dots: .{}.", word);
        } else if (t.kind == TokenKind::name && at_literal()) {
          d.suggestion = fmt::format("is '=' missing after {}?", t.text);
        } else if (t.kind == TokenKind::name) {
          d.suggestion = fmt::format("a string is written in quotes: '{}'", t.text);
        }
        out_.add(std::move(d));
        skip_to_next_value();
        return false;
      }
    }
    a.values.push_back(std::move(v));
    return true;
  }

  detail::Lexer lexer_;
  Token current_;
  Token after_;
  const std::string& path_;
  Diagnostics& out_;
};

}  // namespace

NamelistFile parse_namelist(std::string_view text, const std::string& path, Diagnostics& out) {
  return Parser(text, path, out).run();
}

}  // namespace openpost::input

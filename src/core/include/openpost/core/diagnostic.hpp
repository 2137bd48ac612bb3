#pragma once
// One diagnostic type for every domain (STYLE.md P10): where, what, what was expected, and a
// suggestion. The text is built once, when the diagnostic is made, from a catalog entry.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace openpost {

enum class Severity { note, warning, error };

// A place in an input file; `line` and `column` count from 1, 0 means "unknown".
struct SourceLoc {
  std::string file;
  std::size_t line = 0;
  std::size_t column = 0;
};

// A catalog entry: a stable identifier (tests and users rely on it) and a fmt format string.
// Each domain keeps its entries in one `messages.hpp`; docs/messages.md lists them all.
struct MessageSpec {
  std::string_view id;
  Severity severity;
  std::string_view format;
};

struct Diagnostic {
  Severity severity = Severity::error;
  std::string id;          // catalog identifier, e.g. "TABLE_BREAKPOINTS_NOT_INCREASING"
  SourceLoc loc;           // where in the input, if it came from one
  std::string key_path;    // e.g. "$TABLE 'CD_SPHERE' / X(3)"
  std::string message;     // what is wrong, built from the catalog format
  std::string expected;    // what would have been accepted (allowed set, range, unit)
  std::string suggestion;  // e.g. "did you mean 'ALTITO'?"
};

// Builds a diagnostic from a catalog entry; the arguments fill the entry's format string.
template <typename... Args>
[[nodiscard]] Diagnostic make_diagnostic(const MessageSpec& spec, Args&&... args) {
  Diagnostic d;
  d.severity = spec.severity;
  d.id = std::string(spec.id);
  d.message = fmt::format(fmt::runtime(spec.format), std::forward<Args>(args)...);
  return d;
}

// "file:line:column: error: message [ID]" and indented "expected:" / "hint:" lines.
[[nodiscard]] std::string format_diagnostic(const Diagnostic& d);

// An ordered collection of diagnostics; validation appends to one and keeps going.
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  [[nodiscard]] bool has_errors() const;
  [[nodiscard]] std::size_t error_count() const;
  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  // Orders the diagnostics by file, line and column (stable: same place keeps report order),
  // so that people read them top to bottom.
  void sort_by_location();

 private:
  std::vector<Diagnostic> items_;
};

// Thrown only for failures that cannot travel as a diagnostics list: a run-time failure deep in
// a computation (e.g. a table argument out of range under the ERROR policy). `what()` is the
// formatted diagnostic, built at construction.
class DiagnosticError : public std::runtime_error {
 public:
  explicit DiagnosticError(Diagnostic d)
      : std::runtime_error(format_diagnostic(d)), diagnostic_(std::move(d)) {}
  [[nodiscard]] const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace openpost

#include "openpost/core/diagnostic.hpp"

#include <algorithm>
#include <tuple>

namespace openpost {

namespace {
std::string_view severity_word(Severity s) {
  switch (s) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}
}  // namespace

std::string format_diagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.loc.file.empty()) {
    out += d.loc.file;
    if (d.loc.line > 0) out += fmt::format(":{}", d.loc.line);
    if (d.loc.column > 0) out += fmt::format(":{}", d.loc.column);
    out += ": ";
  }
  out += fmt::format("{}: ", severity_word(d.severity));
  if (!d.key_path.empty()) out += fmt::format("{}: ", d.key_path);
  out += fmt::format("{} [{}]", d.message, d.id);
  if (!d.expected.empty()) out += fmt::format("\n    expected: {}", d.expected);
  if (!d.suggestion.empty()) out += fmt::format("\n    hint: {}", d.suggestion);
  return out;
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

void Diagnostics::sort_by_location() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.loc.file, a.loc.line, a.loc.column) < std::tie(b.loc.file, b.loc.line, b.loc.column);
  });
}

}  // namespace openpost

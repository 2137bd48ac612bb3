#include "openpost/input/deck_reader.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bind.hpp"
#include "deck_builder.hpp"
#include "openpost/core/text.hpp"
#include "openpost/input/deck_messages.hpp"
#include "openpost/input/namelist.hpp"
#include "openpost/input/overrides.hpp"

namespace openpost::input {

namespace {

std::optional<Deck> parse_bind_build(std::string_view text, const std::string& path,
                                     std::span<const std::string> overrides, Diagnostics& out) {
  const std::size_t errors_before = out.error_count();
  NamelistFile file = parse_namelist(text, path, out);
  apply_overrides(file, overrides, out);
  // After a syntax error, recovery may have cut groups short or skipped values: binding them
  // would mostly report consequences, so the reader stops at the syntax (all of it reported).
  if (out.error_count() != errors_before) return std::nullopt;
  const UnitSystem units = declared_units(file);
  std::optional<Deck> deck = build_deck(bind_groups(file, units, out), units, path, out);
  if (out.error_count() != errors_before) return std::nullopt;
  deck->overrides.assign(overrides.begin(), overrides.end());
  return deck;
}

}  // namespace

std::optional<Deck> read_deck_text(std::string_view text, const std::string& path, Diagnostics& out,
                                   std::span<const std::string> overrides) {
  std::optional<Deck> deck = parse_bind_build(text, path, overrides, out);
  out.sort_by_location();
  return deck;
}

std::optional<Deck> read_deck(const std::string& path, Diagnostics& out, std::span<const std::string> overrides) {
  std::error_code ec;
  // A folder opens as an empty stream on Linux: say what it is (it said "no $GENDAT group").
  const bool folder = std::filesystem::is_directory(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (folder || !in) {
    Diagnostic d = make_diagnostic(messages::kDeckUnreadable, folder ? "it is a folder, not a file" : std::strerror(errno));
    d.loc.file = path;
    d.expected = "a readable deck file";
    out.add(std::move(d));
    return std::nullopt;
  }
  // At most kMaxDeckBytes: a deck is text a person writes (/dev/zero never ended).
  std::string text(kMaxDeckBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxDeckBytes) {
    Diagnostic d = make_diagnostic(messages::kDeckTooLarge, kMaxDeckBytes / (1024 * 1024));
    d.loc.file = path;
    d.expected = "a deck of at most 16 MiB";
    out.add(std::move(d));
    return std::nullopt;
  }
  // A Latin-1 file name, say: the deck is read and flown, and summary.json names it as best it can.
  if (first_invalid_utf8(path) != std::string::npos) {
    Diagnostic d = make_diagnostic(messages::kDeckPathNotUtf8);
    d.loc.file = path;
    d.expected = "a file name in UTF-8";
    out.add(std::move(d));
  }
  return read_deck_text(text, path, out, overrides);
}

}  // namespace openpost::input

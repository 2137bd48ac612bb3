#pragma once
// The deck reader's one entry point: lex and parse (namelist.hpp), bind to the schema
// (schema.hpp), validate the whole deck, and return it, or nothing and every problem found.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::input {

// The largest deck read_deck takes (a larger file, or a stream that does not end, is DECK_TOO_LARGE).
inline constexpr std::size_t kMaxDeckBytes = 16 * 1024 * 1024;

// Reads the deck at `path`, with the command line's `overrides` (overrides.hpp) applied to its
// groups. Diagnostics (errors and warnings) go to `out`; a deck is returned only when there is no
// error.
[[nodiscard]] std::optional<Deck> read_deck(const std::string& path, Diagnostics& out,
                                            std::span<const std::string> overrides = {});

// The same for deck text already in memory; `path` names it in messages.
[[nodiscard]] std::optional<Deck> read_deck_text(std::string_view text, const std::string& path, Diagnostics& out,
                                                 std::span<const std::string> overrides = {});

}  // namespace openpost::input

#pragma once
// "Did you mean ...?" for misspelt names (STYLE.md P10): the closest candidate by
// case-insensitive optimal-string-alignment distance (Levenshtein plus adjacent transpositions).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace openpost {

// Edit distance between a and b, ignoring ASCII case.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if one is near enough to be a plausible misspelling: at most
// one edit for words of up to four letters, otherwise at most a third of the word's length.
// Ties go to the earliest candidate.
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view word,
                                                      std::span<const std::string_view> candidates);

}  // namespace openpost

#pragma once
// Where a deck problem is reported: at the input that causes it (where its group set it, for a
// value carried from an earlier phase too), else at the fallback (the phase's $GENDAT).

#include <optional>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"

namespace openpost::scenario {

[[nodiscard]] inline SourceLoc input_loc(const input::InputSet& inputs, std::optional<input::InputId> id,
                                         const SourceLoc& fallback) {
  const input::InputValue* value = id ? inputs.find(*id) : nullptr;
  return value ? value->loc : fallback;
}

}  // namespace openpost::scenario

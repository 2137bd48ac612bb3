#pragma once
// The $TABLE specs a phase's table inputs name (CDT(1..8) = 'CD0', ..., XCGT = 'CG'), for the
// builders of the vehicle models' settings (here and in sim). A name no $TABLE has gives nothing:
// the deck reader reports it (TABLE_UNDEFINED).

#include <optional>
#include <vector>

#include "openpost/input/deck.hpp"
#include "openpost/math/table_spec.hpp"

namespace openpost::input {

// The tables array input `id` names, in element order, skipping unset and '' elements.
[[nodiscard]] std::vector<math::TableSpec> tables_named(const Deck& deck, const InputSet& inputs,
                                                        InputId id);

// The table element `element` of input `id` names, if any.
[[nodiscard]] std::optional<math::TableSpec> table_named(const Deck& deck, const InputSet& inputs,
                                                         InputId id, std::size_t element = 1);

}  // namespace openpost::input

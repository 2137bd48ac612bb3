#pragma once
// A reference to one element of a $GENDAT input, as $SEARCH's INDVR writes it: 'PITPC(2)',
// 'WGTSG', 'STEER(1,3)'.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "openpost/input/schema.hpp"

namespace openpost::input {

struct InputReference {
  InputId input;
  std::size_t element = 1;  // 1-based, Fortran order for 2-D inputs
};

// Whether a search may vary the input (INDVR): a real $GENDAT input, event inputs such as an
// event's criterion VALUE or impulse DELV included; not the event number EVENT itself.
[[nodiscard]] bool can_be_varied(const InputSpec& spec);

// The reference `text` names, or nullopt if it is malformed or names no input a search may vary
// (or an element the input does not have).
[[nodiscard]] std::optional<InputReference> parse_input_reference(std::string_view text);

// The name part of `text` ("PITPC" of "PITPC(2)"), for suggestions.
[[nodiscard]] std::string reference_name(std::string_view text);

// "PITPC(2)" or "WGTSG": the canonical spelling of a reference.
[[nodiscard]] std::string format_input_reference(const InputReference& ref);

}  // namespace openpost::input

#pragma once
// A choice input as the enum it stands for (STYLE.md P10: each fact once). A table of
// Choice{name, value} pairs maps the choices of one input; maps_every_choice checks at compile
// time that it maps every choice the catalog gives that input and nothing else, so a choice added
// to the catalog cannot fall back silently:
//
//   constexpr std::array kHoldDowns{input::Choice{"NONE", HoldDown::none}, ...};
//   static_assert(input::maps_every_choice("HOLDDN", kHoldDowns));
//   const HoldDown option = input::choice(inputs, input::input_id("HOLDDN"), kHoldDowns);

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "openpost/input/deck.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::input {

template <class Enum>
struct Choice {
  std::string_view name;  // as the catalog spells it (upper case)
  Enum value;
};
template <class Enum>
Choice(std::string_view, Enum) -> Choice<Enum>;  // clang before 17 deduces no aggregate

template <class Enum, std::size_t N>
consteval bool maps_every_choice(std::string_view input, const std::array<Choice<Enum>, N>& names) {
  for (const InputSpec& spec : catalog::kInputs) {
    if (spec.name != input) continue;
    if (spec.choices.size() != N) return false;
    for (std::string_view c : spec.choices) {
      bool mapped = false;
      for (const Choice<Enum>& n : names) mapped = mapped || n.name == c;
      if (!mapped) return false;
    }
    return true;
  }
  return false;  // no input of that name
}

// The value of element `element` of choice input `id` in force, or of the catalog's default. The
// deck was validated: a text no pair maps is a bug of the program (std::logic_error).
template <class Enum, std::size_t N>
[[nodiscard]] Enum choice(const InputSet& inputs, InputId id, const std::array<Choice<Enum>, N>& names,
                          std::size_t element = 1) {
  std::optional<std::string> text = inputs.text(id, element);
  if (!text)
    if (const std::optional<Scalar>& d = catalog_default(id))
      if (const auto* s = std::get_if<std::string>(&*d)) text = *s;
  if (text)
    for (const Choice<Enum>& c : names)
      if (c.name == *text) return c.value;
  throw std::logic_error("choice input " + std::string(input_spec(id).name) + " = '" + text.value_or("") +
                         "' passed the deck's validation but no value stands for it");
}

// The catalog's name of `value` (for messages).
template <class Enum, std::size_t N>
[[nodiscard]] constexpr std::string_view choice_name(const std::array<Choice<Enum>, N>& names, Enum value) {
  for (const Choice<Enum>& c : names)
    if (c.value == value) return c.name;
  return {};
}

}  // namespace openpost::input

#include "openpost/input/deck_tables.hpp"

#include <string>

namespace openpost::input {

std::vector<math::TableSpec> tables_named(const Deck& deck, const InputSet& inputs, InputId id) {
  std::vector<math::TableSpec> specs;
  const InputValue* value = inputs.find(id);
  if (!value) return specs;
  for (std::size_t e = 1; e <= value->elements.size(); ++e)
    if (std::optional<math::TableSpec> spec = table_named(deck, inputs, id, e)) specs.push_back(std::move(*spec));
  return specs;
}

std::optional<math::TableSpec> table_named(const Deck& deck, const InputSet& inputs, InputId id,
                                           std::size_t element) {
  const std::optional<std::string> name = inputs.text(id, element);
  if (!name || name->empty()) return std::nullopt;
  const DeckTable* table = deck.find_table(*name);
  return table ? std::optional<math::TableSpec>(table->spec) : std::nullopt;
}

}  // namespace openpost::input

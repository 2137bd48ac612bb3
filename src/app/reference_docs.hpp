#pragma once
// The reference pages generated from the schema, the variable dictionary and the message
// catalogs, so the documentation cannot drift from the program (docs/*.md; test docs.up_to_date).

#include <string>

namespace openpost::app {

[[nodiscard]] std::string deck_reference_markdown();  // docs/deck-reference.md
[[nodiscard]] std::string variables_markdown();       // docs/variables.md
[[nodiscard]] std::string messages_markdown();        // docs/messages.md

}  // namespace openpost::app

#pragma once
// $GENDAT inputs of mass properties, propulsion, impulsive velocity additions and velocity losses (manual Sections V, VI, VII): rows of the deck schema (input_catalog.hpp).

#include <array>

#include "openpost/input/catalog/catalog_common.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<InputSpec, 0> kPropulsionInputs{};

}  // namespace openpost::input::catalog

#pragma once
// $GENDAT inputs of aerodynamic heating (manual Eqs. V-23 to V-39): rows of the deck schema (input_catalog.hpp).

#include <array>

#include "openpost/input/catalog/catalog_common.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<InputSpec, 0> kHeatingInputs{};

}  // namespace openpost::input::catalog

#pragma once
// $GENDAT inputs of steering (manual Eqs. V-40 to V-68): rows of the deck schema (input_catalog.hpp).

#include <array>

#include "openpost/input/catalog/catalog_common.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<InputSpec, 0> kSteeringInputs{};

}  // namespace openpost::input::catalog

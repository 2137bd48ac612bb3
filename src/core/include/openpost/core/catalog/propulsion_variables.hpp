#pragma once
// Output variables of mass properties, propulsion, impulsive velocity additions and velocity losses (manual Sections V, VI, VII): rows of the variable dictionary (variable_catalog.hpp).

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

inline constexpr std::array<VariableInfo, 0> kPropulsionVariables{};

}  // namespace openpost::catalog

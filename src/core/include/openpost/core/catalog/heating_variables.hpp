#pragma once
// Output variables of aerodynamic heating (manual Eqs. V-23 to V-39): rows of the variable dictionary (variable_catalog.hpp).

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

inline constexpr std::array<VariableInfo, 0> kHeatingVariables{};

}  // namespace openpost::catalog

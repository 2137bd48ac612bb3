#pragma once
// Output variables of steering: attitude angles, body rates, quaternion (manual Eqs. V-40 to V-68): rows of the variable dictionary (variable_catalog.hpp).

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

inline constexpr std::array<VariableInfo, 0> kSteeringVariables{};

}  // namespace openpost::catalog

#pragma once
// Short names the catalog files share.

#include <numbers>

#include "openpost/input/input_spec.hpp"

namespace openpost::input::catalog {

using D = Dimension;
using V = ValueType;
using S = Scope;
using G = GroupKind;
inline constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace openpost::input::catalog

#pragma once
// The 1962 standard's temperature profile from 90 to 700 km geometric: T_MB at each base, linear
// in geometric altitude up to the next. The Patrick AFB 1963 atmosphere uses the same profile
// above 90 km (manual Table IV-3; our OCR copy misreads one lapse rate, which the T_MB column and
// this profile correct: 4.0 K/km from 230 km, not 4.9). Private to the atmosphere library.

#include <vector>

#include "openpost/atmosphere/hydrostatics.hpp"

namespace openpost::atmosphere::detail {

// The layers from 90 km up, pressures zero (the caller sets the base pressure).
[[nodiscard]] std::vector<LayerBase> thermosphere_1962_layers();

}  // namespace openpost::atmosphere::detail

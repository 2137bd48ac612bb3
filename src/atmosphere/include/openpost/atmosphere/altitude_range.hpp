#pragma once
// The altitudes an atmosphere model is defined at, and what it does when asked outside them (deck
// ATMOUT), the policy a table follows outside its breakpoints (deck OUTSIDE, math::OutOfRange):
//   clamp: evaluate at the nearest limit (the floor's or the ceiling's values), and count the
//          evaluations that did (Atmosphere::clamp_count) so that a run can warn of them;
//   error: throw DiagnosticError ATMOSPHERE_ALTITUDE_OUT_OF_RANGE with the model, the altitude
//          and the range, as a table under OUTSIDE = 'ERROR' throws TABLE_ARGUMENT_OUT_OF_RANGE.
// Inside the range both give the model's own values, bit for bit.

#include <limits>

namespace openpost::atmosphere {

enum class AltitudeOutside { clamp, error };

struct AltitudeRange {
  double floor_m = -std::numeric_limits<double>::infinity();    // geometric
  double ceiling_m = std::numeric_limits<double>::infinity();
};

}  // namespace openpost::atmosphere

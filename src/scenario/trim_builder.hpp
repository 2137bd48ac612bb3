#pragma once
// The static-trim model of a phase, from the trim inputs in force (TRIM, TRIMOD, XCG YCG ZCG,
// XCGT YCGT ZCGT, XREF YREF ZREF, CMT, CLNT, TRIMLP, TRIMLY, TRIMTL, TRIMIT), checked against the
// phase's aerodynamics and engines (whose ENGTRM and XENG YENG ZENG input::propulsion_settings reads):
// docs/trim.md.

#include <optional>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck.hpp"
#include "openpost/vehicle/aerodynamics.hpp"
#include "openpost/vehicle/propulsion.hpp"
#include "openpost/vehicle/trim.hpp"

namespace openpost::scenario {

[[nodiscard]] std::optional<vehicle::TrimModel> trim(const input::Deck& deck, const input::InputSet& inputs,
                                                     const vehicle::AerodynamicsModel& aero,
                                                     const vehicle::PropulsionModel& propulsion, Diagnostics& out);

}  // namespace openpost::scenario

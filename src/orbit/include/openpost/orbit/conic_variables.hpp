#pragma once
// The conic's entries in the variable dictionary (the "orbit" block of core/variable_catalog.hpp).

#include "openpost/core/variable_values.hpp"
#include "openpost/orbit/conic.hpp"

namespace openpost::orbit {

// Sets every "orbit" variable from `conic` except ALTA and ALTP: those are altitudes over the
// planet's surface, which the caller sets from the apsis radii and perigee_latitude_rad
// (h_p = r_p - R_s(phi_p), h_a = r_a - R_s(phi_p), VII-1).
void set_conic_variables(const ConicElements& conic, VariableValues& values);

}  // namespace openpost::orbit

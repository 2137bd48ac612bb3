#pragma once
// ATMOS = 'US1976': the 1976 U.S. Standard Atmosphere (NOAA-S/T 76-1562), the atmosphere of the
// NESC check-cases. Below 86 km: seven layers with T_M linear in geopotential altitude
// H = r0 Z / (r0 + Z), r0 = 6356.766 km, from the geometric altitude Z; the kinetic temperature
// is T_M M/M0 with the standard's M/M0 table between 80 and 86 km. From 86 km:
// Us1976Thermosphere. The speed of sound is (gamma R* T / M)^(1/2) with M from the model (the
// standard tabulates it only to 86 km); the viscosity is Sutherland's law at the kinetic T.
// Below 86 km the sea-level constants are the SI definition's or the English tables' rounded
// ones (Us1976Constants); the thermosphere is the same for both. Below -5 km, the standard's
// floor: the values at -5 km, counted, or an error (AltitudeOutside).

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/atmosphere/hydrostatics.hpp"
#include "openpost/atmosphere/settings.hpp"
#include "openpost/atmosphere/us1976_thermosphere.hpp"
#include "openpost/math/table.hpp"

namespace openpost::atmosphere {

// The standard's lowest altitude (geometric): below it, Us1976Settings::outside.
inline constexpr double kUs1976Floor_m = -5000.0;

class Us1976Atmosphere final : public Atmosphere {
 public:
  explicit Us1976Atmosphere(Us1976Constants constants = Us1976Constants::si,
                            AltitudeOutside outside = AltitudeOutside::clamp);

  [[nodiscard]] AtmosphereState evaluate(double altitude_m) const override;

 private:
  double gas_constant_J_kg_K_;  // R = R*/M0, or P0 / (rho0 T0) for the English tables
  GeopotentialLayers layers_;
  math::Table1D molecular_weight_ratio_;  // M/M0 versus geometric altitude, 80-86 km
  Us1976Thermosphere thermosphere_;
};

}  // namespace openpost::atmosphere

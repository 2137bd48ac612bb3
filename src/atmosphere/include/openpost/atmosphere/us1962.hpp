#pragma once
// ATMOS = 'US1962': the 1962 U.S. Standard Atmosphere as POST formulates it (manual Eq. IV-6 to
// IV-10, Table IV-1). The molecular weight is held at M0 at every altitude, as in POST, so the
// temperature returned is the molecular-scale temperature T_M, from which density, speed of
// sound and viscosity follow (Eq. IV-9). Above 90 km the thermosphere follows
// Us1962Settings::thermosphere; docs/atmosphere.md gives the differences.

#include <optional>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/atmosphere/settings.hpp"
#include "openpost/atmosphere/hydrostatics.hpp"

namespace openpost::atmosphere {

// The 1962 standard's lowest altitude (geometric): below it, Us1962Settings::outside.
inline constexpr double kUs1962Floor_m = -5000.0;

class Us1962Atmosphere final : public Atmosphere {
 public:
  explicit Us1962Atmosphere(const Us1962Settings& settings);

  [[nodiscard]] AtmosphereState evaluate(double altitude_m) const override;

 private:
  double radius_m_;
  GeopotentialLayers below_;       // all altitudes (POST) or up to 90 km (standard)
  std::optional<GeometricLayers> above_90_km_;  // the standard's geometric layers only
};

}  // namespace openpost::atmosphere

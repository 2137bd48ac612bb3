#pragma once
// ATMOS = 'PATRICK1963': the 1963 Patrick AFB reference atmosphere (manual Eq. IV-11 to IV-15,
// Table IV-3), reconstructed, because POST's polynomial coefficients (Table IV-2) are missing
// from our copy of the manual (numerical_data.md 2.1). docs/atmosphere.md says exactly what is
// reconstructed. By altitude h (geometric, m):
//   below 0 km:        the sea-level values (counted), or an error: AltitudeOutside.
//   0 to 66 km:        the tabulated p and rho (patrick1963_data.cpp), ln p and ln rho
//                      interpolated by the cubic of math::Table; T = p / (rho R*/M0).
//   66 to 83.004 km:   a bridge with no data behind it: T linear from the tabulated 66-km value
//                      to the manual's 180.65 K at 83.004 km, p hydrostatic from 66 km.
//   83.004 to 90 km:   isothermal 180.65 K, Eq. IV-11 region 3, IV-12 region 3.
//   90 to 700 km:      T_M linear in h by Table IV-3, p by the hydrostatic integral with the
//                      manual's gravity constant 1.373301523e12 and radius 6 344 860 m (IV-11
//                      region 4); above 700 km isothermal at 2700.65 K.
// rho = p M0 / (R* T) above 66 km (Eq. IV-13), speed of sound 20.046707 T^(1/2) (Eq. IV-15),
// viscosity by Sutherland's law.

#include <span>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/atmosphere/hydrostatics.hpp"
#include "openpost/math/table.hpp"

namespace openpost::atmosphere {

struct Patrick1963Row {
  double altitude_m;
  double pressure_mb;
  double density_kg_m3;
};

class Patrick1963Atmosphere final : public Atmosphere {
 public:
  // The tabulated levels, or any strictly increasing subset of at least four (tests thin the
  // table to measure its interpolation error); the bridge starts at the last one.
  // Below the first level (sea level for the tabulated rows), `outside` says (AltitudeOutside).
  explicit Patrick1963Atmosphere(std::span<const Patrick1963Row> rows = tabulated_rows(),
                                 AltitudeOutside outside = AltitudeOutside::clamp);

  [[nodiscard]] AtmosphereState evaluate(double altitude_m) const override;

  // The tabulated levels, 0 to 66 km.
  [[nodiscard]] static std::span<const Patrick1963Row> tabulated_rows();
  // The layers above the table: bridge, Eq. IV-11 region 3, Table IV-3 (base pressures chained).
  [[nodiscard]] std::span<const LayerBase> upper_layers() const { return upper_.bases(); }

 private:
  math::Table1D log_pressure_;
  math::Table1D log_density_;
  double table_top_m_;
  GeometricLayers upper_;
};

}  // namespace openpost::atmosphere

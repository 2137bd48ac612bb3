#pragma once
// The 1976 U.S. Standard Atmosphere from 86 to 1000 km geometric altitude.
//
// Temperature: the standard's defining equations (summarised in numerical_data.md 3.4), exact. Pressure and molecular weight: the standard obtains them by
// integrating the diffusion equations of six species; this model interpolates the standard's
// published table of p and M instead (87 altitudes, 1-2 km apart to 120 km, 5-10 km to 500 km,
// 25 km above, and the published 100-km value), ln p and M by the cubic of math::Table, and
// density is p M / (R* T).
// Above 1000 km the gas is continued isothermally at the 1000-km T and M with inverse-square
// gravity. docs/atmosphere.md gives the interpolation error found.

#include <span>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/math/table.hpp"

namespace openpost::atmosphere {

struct Us1976TableRow {
  double altitude_m;  // geometric
  double pressure_Pa;
  double molecular_weight_kg_kmol;
};

class Us1976Thermosphere {
 public:
  // The published rows (first row at 86 km), or any strictly increasing subset of at least four
  // rows (tests thin the table to measure its interpolation error).
  explicit Us1976Thermosphere(std::span<const Us1976TableRow> rows = published_rows());

  // The standard's table of p and M, 86 to 1000 km (as in us1976_upper_table.csv).
  [[nodiscard]] static std::span<const Us1976TableRow> published_rows();

  // Kinetic temperature T(Z), 86 km <= Z (above 1000 km the same law, which tends to T_inf).
  [[nodiscard]] static double temperature_K(double altitude_m);

  [[nodiscard]] AtmosphereState evaluate(double altitude_m) const;

 private:
  math::Table1D log_pressure_;
  math::Table1D molecular_weight_;
  double top_altitude_m_;
};

}  // namespace openpost::atmosphere

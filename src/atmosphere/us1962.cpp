#include "openpost/atmosphere/us1962.hpp"

#include "thermosphere_1962.hpp"

#include <array>
#include <utility>
#include <vector>

#include "openpost/core/units.hpp"

namespace openpost::atmosphere {

namespace {

// Table IV-1 as printed, in its English units: H_B (ft, geopotential), P_B (lbf/ft^2),
// T_MB (degR), L_MB (degR/ft). Four figures are corrected where the OCR text of our copy
// misreads a digit; each correction is forced by the table's own consistency (the row's
// geometric base, or Eq. IV-8 from the row before reproducing the next P_B to 4e-7):
//   row 8 P_B 0.21673064-1 (OCR "-3"; the 79 km' base, 1.0377 Pa),
//   row 11 T_MB 469.17 (OCR "459.17"; 260.65 K at 110 km, which L_MB of row 10 reaches),
//   row 12 H_B 386 406.39 (OCR "396 406.39"; 120 km geometric = 117.777 km'),
//   row 13 P_B 0.10586108-4 (OCR "0.10566108-4"; Eq. IV-8 from row 12 gives 0.1058608-4).
struct TableIv1Row {
  double base_ft;
  double pressure_lbf_ft2;
  double temperature_R;
  double lapse_R_ft;
};

constexpr std::array<TableIv1Row, 22> table_iv1{{
    {0.0, 0.21162166e4, 518.67, -0.35661600e-2},
    {36089.239, 0.47268050e3, 389.97, 0.0},
    {65616.797, 0.11434543e3, 389.97, 0.54863995e-3},
    {104986.87, 0.18128948e2, 411.57, 0.15361920e-2},
    {154199.48, 0.23163263e1, 487.17, 0.0},
    {170603.68, 0.12322602e1, 487.17, -0.10972801e-2},
    {200131.23, 0.38032532e0, 454.77, -0.21945600e-2},
    {259186.35, 0.21673064e-1, 325.17, 0.0},
    {291151.57, 0.34333824e-2, 325.17, 0.16953850e-2},
    {323002.74, 0.62814785e-3, 379.17, 0.28345707e-2},
    {354753.59, 0.15361733e-3, 469.17, 0.56867005e-2},
    {386406.39, 0.52676024e-4, 649.17, 0.11443751e-1},
    {480781.04, 0.10586108e-4, 1729.17, 0.86358208e-2},
    {512046.16, 0.77263469e-5, 1999.17, 0.57749093e-2},
    {543215.48, 0.58405376e-5, 2179.17, 0.40610461e-2},
    {605268.45, 0.35246030e-5, 2431.17, 0.29274135e-2},
    {728243.91, 0.14559124e-5, 2791.17, 0.23812804e-2},
    {939894.74, 0.39418091e-6, 3295.17, 0.20152600e-2},
    {1234645.7, 0.84380249e-7, 3889.17, 0.16354849e-2},
    {1520799.4, 0.22945543e-7, 4357.17, 0.11010085e-2},
    {1798726.4, 0.72259271e-8, 4663.17, 0.73319725e-3},
    {2068776.5, 0.24958752e-8, 4861.17, 0.0},
}};

std::vector<LayerBase> post_layers() {
  constexpr double psf_to_Pa = kPoundForce_N / (kFoot_m * kFoot_m);
  std::vector<LayerBase> bases;
  for (const TableIv1Row& row : table_iv1) {
    bases.push_back({row.base_ft * kFoot_m, row.temperature_R * kRankine_K, row.lapse_R_ft * kRankine_K / kFoot_m,
                     row.pressure_lbf_ft2 * psf_to_Pa});
  }
  return bases;
}

// The 1962 standard's own definition (numerical_data.md 3.5): geopotential bases to 79 km'
// (km', K/km'), then geometric bases from 90 km with T_M linear in geometric altitude.
constexpr double kGeometricFrom_m = 90000.0;

std::vector<LayerBase> standard_geopotential_layers() {
  constexpr std::array<std::array<double, 3>, 8> rows{{{0.0, 288.15, -6.5},
                                                       {11.0, 216.65, 0.0},
                                                       {20.0, 216.65, 1.0},
                                                       {32.0, 228.65, 2.8},
                                                       {47.0, 270.65, 0.0},
                                                       {52.0, 270.65, -2.0},
                                                       {61.0, 252.65, -4.0},
                                                       {79.0, 180.65, 0.0}}};
  std::vector<LayerBase> bases;
  for (const auto& [base_km, temperature_K, lapse_K_km] : rows) {
    bases.push_back({base_km * 1000.0, temperature_K, lapse_K_km / 1000.0, 0.0});
  }
  bases.front().pressure_Pa = kSeaLevelPressure_Pa;
  return bases;
}

std::vector<LayerBase> standard_geometric_layers(double pressure_at_90_km_Pa) {
  std::vector<LayerBase> bases = detail::thermosphere_1962_layers();
  bases.front().pressure_Pa = pressure_at_90_km_Pa;
  return bases;
}

}  // namespace

Us1962Atmosphere::Us1962Atmosphere(const Us1962Settings& settings)
    : Atmosphere("US1962", AltitudeRange{.floor_m = kUs1962Floor_m}, settings.outside),
      radius_m_(settings.geopotential_radius_m),
      below_(settings.thermosphere == Us1962Thermosphere::post_table_iv1
                 ? GeopotentialLayers(post_layers())
                 : GeopotentialLayers::chained(standard_geopotential_layers())) {
  if (settings.thermosphere == Us1962Thermosphere::standard_geometric) {
    const double p90 = below_.at(geopotential_altitude_m(kGeometricFrom_m, radius_m_)).pressure_Pa;
    above_90_km_.emplace(standard_geometric_layers(p90), radius_m_, kHydrostaticConstant_K_m);
  }
}

AtmosphereState Us1962Atmosphere::evaluate(double requested_altitude_m) const {
  const double altitude_m = admitted_altitude_m(requested_altitude_m);
  const TemperaturePressure tp = above_90_km_ && altitude_m >= kGeometricFrom_m
                                     ? above_90_km_->at(altitude_m)
                                     : below_.at(geopotential_altitude_m(altitude_m, radius_m_));  // Eq. IV-6
  return {tp.pressure_Pa, gas_density_kg_m3(tp.pressure_Pa, tp.temperature_K), tp.temperature_K,
          speed_of_sound_m_s(tp.temperature_K), sutherland_viscosity_Pa_s(tp.temperature_K)};  // Eq. IV-9
}

}  // namespace openpost::atmosphere

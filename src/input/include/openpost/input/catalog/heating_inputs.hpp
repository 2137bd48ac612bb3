#pragma once
// $GENDAT inputs of aerodynamic heating (manual Eqs. V-23 to V-39): rows of the deck schema (input_catalog.hpp).
// The manual's symbol list names no heating inputs (it lists "nose radius" and "heating ratios"
// without a Fortran name), so these are OpenPOST names. docs/heating.md explains each.

#include <array>

#include "openpost/input/catalog/catalog_common.hpp"
#include "openpost/vehicle/heating.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<std::string_view, 6> kHeatRateOptions = {"NONE",       "CHAPMAN",   "TABLE",
                                                                     "MODCHAPMAN", "TURBULENT", "CENTERLINE"};
inline constexpr std::size_t kMaxHeatingTables = vehicle::kMaxCoefficientTables;
inline constexpr std::size_t kHeatingPanels = vehicle::kHeatingPanelCount;

inline constexpr auto kHeatingInputs = std::to_array<InputSpec>({
    typed_input("HEATOP", V::choice).one_of(kHeatRateOptions).defaults("'NONE'")
        .about("heating", "heat-rate equation of HEATRT: none, Chapman (Eq. V-23), table (V-24), modified Chapman (V-25), turbulent (V-26) or maximum centreline heating (V-27 to V-30) (OpenPOST input)"),
    real_input("RNOSE", D::length).above(0.0)
        .about("heating", "nose radius R_N of Chapman's equation (CHAPMAN, MODCHAPMAN) (OpenPOST input)"),
    real_input("RHOHT", D::density).above(0.0).defaults("1.225")
        .about("heating", "reference density rho_0 of Eqs. V-23, V-26, V-35, V-37 (sea level) (OpenPOST input)"),
    real_input("VCHT", D::speed).above(0.0).defaults("7924.8")
        .about("heating", "reference circular orbital velocity V_c of Eqs. V-23, V-26, V-35, V-37 (26 000 ft/s) (OpenPOST input)"),
    typed_input("HEATT", V::table_name).of(D::heat_flux).array(kMaxHeatingTables)
        .about("heating", "HEATOP = 'TABLE': heat-rate tables Q_t(x1, x2, x3) of Eq. V-24, summed (OpenPOST input)"),
    typed_input("HFACT", V::table_name).of(D::dimensionless).array(kMaxHeatingTables)
        .about("heating", "MODCHAPMAN, TURBULENT: factor tables Q_t(x1, x2, x3) of Eqs. V-25, V-26, summed (none: 1) (OpenPOST input)"),
    real_input("HRATIO").at_least(0.0).array(kHeatingPanels).defaults("0.0")
        .about("heating", "heat ratio H_i of panel i to the heat rate calculation, Eq. V-38 (OpenPOST input)"),
    real_input("PANWA", D::pressure).at_least(0.0).array(kHeatingPanels).defaults("0.0")
        .about("heating", "weight per unit area of panel i, w_u_i of Eq. V-39 (OpenPOST input)"),
    real_input("PANA", D::area).at_least(0.0).array(kHeatingPanels).defaults("0.0")
        .about("heating", "area of panel i, A_i of Eq. V-39 (OpenPOST input)"),
});

}  // namespace openpost::input::catalog

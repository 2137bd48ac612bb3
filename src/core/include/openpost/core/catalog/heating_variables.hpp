#pragma once
// Output variables of aerodynamic heating (manual Eqs. V-23 to V-39): rows of the variable dictionary (variable_catalog.hpp).
// HEATRT, HTURB and TLHEAT are POST's names; the others are OpenPOST names. Without heating
// (HEATOP = 'NONE') every rate is 0 and the heat loads keep what earlier phases integrated.

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

inline constexpr auto kHeatingVariables = std::to_array<VariableInfo>({
    // heat rates (Eqs. V-23 to V-30)
    {"HEATRT", Dimension::heat_flux, "heating", "heat rate of the option HEATOP selects (Eqs. V-23 to V-30); 0 without heating", ComputedAt::forces},
    {"HTURB", Dimension::heat_flux, "heating", "turbulent-flow heat rate, Eq. V-26 (times HFACT under HEATOP = 'TURBULENT')", ComputedAt::forces},
    {"TLHEAT", Dimension::heat_load, "heating", "total heat, the integral of HEATRT over the flight", ComputedAt::forces},
    // heating indicators (Eqs. V-31 to V-37)
    {"HRQV", Dimension::heat_flux, "heating", "heating-rate indicator q V_A at zero total angle of attack, Eq. V-31 (OpenPOST name)", ComputedAt::forces},
    {"HKGT", Dimension::dimensionless, "heating", "angle-of-attack heating factor K_GT = f(alpha_T, M), Eqs. V-34, V-36 (OpenPOST name)", ComputedAt::forces},
    {"HIQV", Dimension::heat_load, "heating", "heating indicator for zero angle of attack, the integral of q V_A, Eq. V-32 (OpenPOST name)", ComputedAt::forces},
    {"HIALP", Dimension::heat_load, "heating", "heating indicator for non-zero angle of attack, the integral of f q V_A, Eq. V-33 (OpenPOST name)", ComputedAt::forces},
    {"HILAM", Dimension::heat_load, "heating", "laminar heating indicator, Eq. V-35 (Chapman's rate for a 1 ft nose radius times K_GT) (OpenPOST name)", ComputedAt::forces},
    {"HITURB", Dimension::heat_load, "heating", "turbulent heating indicator, Eq. V-37 (OpenPOST name)", ComputedAt::forces},
    // ten-panel model (Eqs. V-38, V-39)
    {"HPANL1", Dimension::heat_load, "heating", "total heat of panel 1, HRATIO(1) TLHEAT, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL2", Dimension::heat_load, "heating", "total heat of panel 2, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL3", Dimension::heat_load, "heating", "total heat of panel 3, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL4", Dimension::heat_load, "heating", "total heat of panel 4, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL5", Dimension::heat_load, "heating", "total heat of panel 5, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL6", Dimension::heat_load, "heating", "total heat of panel 6, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL7", Dimension::heat_load, "heating", "total heat of panel 7, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL8", Dimension::heat_load, "heating", "total heat of panel 8, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL9", Dimension::heat_load, "heating", "total heat of panel 9, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"HPANL10", Dimension::heat_load, "heating", "total heat of panel 10, Eq. V-38 (OpenPOST name)", ComputedAt::forces},
    {"WPANL", Dimension::force, "heating", "total weight of the ten panels, the sum of PANWA(i) PANA(i), Eq. V-39 (OpenPOST name)", ComputedAt::forces},
});

}  // namespace openpost::catalog

#pragma once
// Output variables of static trim (manual Eqs. VI-18 to VI-26): rows of the variable dictionary (variable_catalog.hpp).
// Moments about the centre of gravity in body axes: pitch about y_B (positive nose up), yaw about
// z_B (positive nose right). Without trim (TRIM = 'NONE') every one is 0. docs/trim.md.

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

inline constexpr auto kTrimVariables = std::to_array<VariableInfo>({
    {"XCG", Dimension::length, "trim", "centre of gravity in the body reference frame (x aft), x", ComputedAt::forces},
    {"YCG", Dimension::length, "trim", "centre of gravity in the body reference frame (y right), y", ComputedAt::forces},
    {"ZCG", Dimension::length, "trim", "centre of gravity in the body reference frame (z up), z", ComputedAt::forces},
    {"CM", Dimension::dimensionless, "trim", "pitching-moment coefficient C_M, the sum of the CMT tables (OpenPOST name)", ComputedAt::forces},
    {"CLN", Dimension::dimensionless, "trim", "yawing-moment coefficient C_n, the sum of the CLNT tables (OpenPOST name)", ComputedAt::forces},
    {"AMYB", Dimension::torque, "trim", "total aerodynamic moment about the pitch axis, A_MP (Eq. VI-19)", ComputedAt::forces},
    {"AMZB", Dimension::torque, "trim", "total aerodynamic moment about the yaw axis, A_MY (Eq. VI-23)", ComputedAt::forces},
    {"TTMYB", Dimension::torque, "trim", "thrust moment of the non-trimming engines in pitch, T_M1P (Eq. VI-20)", ComputedAt::forces},
    {"TTMZB", Dimension::torque, "trim", "thrust moment of the non-trimming engines in yaw, T_M1Y (Eq. VI-24)", ComputedAt::forces},
    {"TMYB", Dimension::torque, "trim", "thrust moment of the trimming engines in pitch, T_M2P (Eq. VI-21)", ComputedAt::forces},
    {"TMZB", Dimension::torque, "trim", "thrust moment of the trimming engines in yaw, T_M2Y (Eq. VI-25)", ComputedAt::forces},
    {"TRIMIP", Dimension::angle, "trim", "trim gimbal angle of the trimming engines in pitch, i_p (OpenPOST name)", ComputedAt::forces},
    {"TRIMIY", Dimension::angle, "trim", "trim gimbal angle of the trimming engines in yaw, i_y (OpenPOST name)", ComputedAt::forces},
    {"DELFP", Dimension::angle, "trim", "pitch flap deflection set by flap trim, a table argument (OpenPOST name)", ComputedAt::forces},
    {"DELFY", Dimension::angle, "trim", "yaw flap deflection set by flap trim, a table argument (OpenPOST name)", ComputedAt::forces},
});

}  // namespace openpost::catalog

#pragma once
// Output variables of the frame transformations of manual Section III (Eqs. III-2 to III-11),
// element by element as [IB] is (steering_variables.hpp): rows of the variable dictionary
// (variable_catalog.hpp). Element (i, j) of [XY] is NAMEij; [XY] takes a vector's components in X
// to its components in Y, v_Y = [XY] v_X, so row i is axis i of Y in the axes of X. The manual
// lists each matrix as one symbol, POST's XY(I).

#include <array>
#include <string_view>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

// The matrices in the order of the rows below, nine elements each, row by row.
inline constexpr std::array<std::string_view, 6> kFrameMatrices{"IG", "IL", "IP", "GA", "LB", "RB"};

inline constexpr auto kFrameVariables = std::to_array<VariableInfo>({
    {"IG11", Dimension::dimensionless, "frames", "[IG], inertial to geographic (Eq. III-6; v_G = [IG] v_I), row 1 column 1 (OpenPOST name; POST's IG(I))", ComputedAt::state},
    {"IG12", Dimension::dimensionless, "frames", "[IG] row 1 column 2", ComputedAt::state},
    {"IG13", Dimension::dimensionless, "frames", "[IG] row 1 column 3", ComputedAt::state},
    {"IG21", Dimension::dimensionless, "frames", "[IG] row 2 column 1", ComputedAt::state},
    {"IG22", Dimension::dimensionless, "frames", "[IG] row 2 column 2", ComputedAt::state},
    {"IG23", Dimension::dimensionless, "frames", "[IG] row 2 column 3", ComputedAt::state},
    {"IG31", Dimension::dimensionless, "frames", "[IG] row 3 column 1", ComputedAt::state},
    {"IG32", Dimension::dimensionless, "frames", "[IG] row 3 column 2", ComputedAt::state},
    {"IG33", Dimension::dimensionless, "frames", "[IG] row 3 column 3", ComputedAt::state},
    {"IL11", Dimension::dimensionless, "frames", "[IL], inertial to launch (Eq. III-2; v_L = [IL] v_I), fixed at event 1, row 1 column 1 (OpenPOST name; POST's IL(I))", ComputedAt::state},
    {"IL12", Dimension::dimensionless, "frames", "[IL] row 1 column 2", ComputedAt::state},
    {"IL13", Dimension::dimensionless, "frames", "[IL] row 1 column 3", ComputedAt::state},
    {"IL21", Dimension::dimensionless, "frames", "[IL] row 2 column 1", ComputedAt::state},
    {"IL22", Dimension::dimensionless, "frames", "[IL] row 2 column 2", ComputedAt::state},
    {"IL23", Dimension::dimensionless, "frames", "[IL] row 2 column 3", ComputedAt::state},
    {"IL31", Dimension::dimensionless, "frames", "[IL] row 3 column 1", ComputedAt::state},
    {"IL32", Dimension::dimensionless, "frames", "[IL] row 3 column 2", ComputedAt::state},
    {"IL33", Dimension::dimensionless, "frames", "[IL] row 3 column 3", ComputedAt::state},
    {"IP11", Dimension::dimensionless, "frames", "[IP], inertial to planet-fixed (Eq. III-10; r_P = [IP] r_I), turning at OMEGA, row 1 column 1 (OpenPOST name; POST's IP(I))", ComputedAt::state},
    {"IP12", Dimension::dimensionless, "frames", "[IP] row 1 column 2", ComputedAt::state},
    {"IP13", Dimension::dimensionless, "frames", "[IP] row 1 column 3", ComputedAt::state},
    {"IP21", Dimension::dimensionless, "frames", "[IP] row 2 column 1", ComputedAt::state},
    {"IP22", Dimension::dimensionless, "frames", "[IP] row 2 column 2", ComputedAt::state},
    {"IP23", Dimension::dimensionless, "frames", "[IP] row 2 column 3", ComputedAt::state},
    {"IP31", Dimension::dimensionless, "frames", "[IP] row 3 column 1", ComputedAt::state},
    {"IP32", Dimension::dimensionless, "frames", "[IP] row 3 column 2", ComputedAt::state},
    {"IP33", Dimension::dimensionless, "frames", "[IP] row 3 column 3", ComputedAt::state},
    {"GA11", Dimension::dimensionless, "frames", "[GA], geographic to the atmosphere-relative velocity frame A (Eq. III-8; x_A along V_A), row 1 column 1 (OpenPOST name; POST's GA(I))", ComputedAt::state},
    {"GA12", Dimension::dimensionless, "frames", "[GA] row 1 column 2", ComputedAt::state},
    {"GA13", Dimension::dimensionless, "frames", "[GA] row 1 column 3", ComputedAt::state},
    {"GA21", Dimension::dimensionless, "frames", "[GA] row 2 column 1", ComputedAt::state},
    {"GA22", Dimension::dimensionless, "frames", "[GA] row 2 column 2", ComputedAt::state},
    {"GA23", Dimension::dimensionless, "frames", "[GA] row 2 column 3", ComputedAt::state},
    {"GA31", Dimension::dimensionless, "frames", "[GA] row 3 column 1", ComputedAt::state},
    {"GA32", Dimension::dimensionless, "frames", "[GA] row 3 column 2", ComputedAt::state},
    {"GA33", Dimension::dimensionless, "frames", "[GA] row 3 column 3", ComputedAt::state},
    {"LB11", Dimension::dimensionless, "frames", "[LB], launch to body (Eqs. III-4, III-5; v_B = [LB] v_L) = [IB][IL]^T, row 1 column 1 (OpenPOST name; POST's LB(I))", ComputedAt::late},
    {"LB12", Dimension::dimensionless, "frames", "[LB] row 1 column 2", ComputedAt::late},
    {"LB13", Dimension::dimensionless, "frames", "[LB] row 1 column 3", ComputedAt::late},
    {"LB21", Dimension::dimensionless, "frames", "[LB] row 2 column 1", ComputedAt::late},
    {"LB22", Dimension::dimensionless, "frames", "[LB] row 2 column 2", ComputedAt::late},
    {"LB23", Dimension::dimensionless, "frames", "[LB] row 2 column 3", ComputedAt::late},
    {"LB31", Dimension::dimensionless, "frames", "[LB] row 3 column 1", ComputedAt::late},
    {"LB32", Dimension::dimensionless, "frames", "[LB] row 3 column 2", ComputedAt::late},
    {"LB33", Dimension::dimensionless, "frames", "[LB] row 3 column 3", ComputedAt::late},
    {"RB11", Dimension::dimensionless, "frames", "[RB], body reference to body (Eq. III-11), the constant diag(-1, 1, -1), row 1 column 1 (OpenPOST name; POST's RB(I))", ComputedAt::state},
    {"RB12", Dimension::dimensionless, "frames", "[RB] row 1 column 2", ComputedAt::state},
    {"RB13", Dimension::dimensionless, "frames", "[RB] row 1 column 3", ComputedAt::state},
    {"RB21", Dimension::dimensionless, "frames", "[RB] row 2 column 1", ComputedAt::state},
    {"RB22", Dimension::dimensionless, "frames", "[RB] row 2 column 2", ComputedAt::state},
    {"RB23", Dimension::dimensionless, "frames", "[RB] row 2 column 3", ComputedAt::state},
    {"RB31", Dimension::dimensionless, "frames", "[RB] row 3 column 1", ComputedAt::state},
    {"RB32", Dimension::dimensionless, "frames", "[RB] row 3 column 2", ComputedAt::state},
    {"RB33", Dimension::dimensionless, "frames", "[RB] row 3 column 3", ComputedAt::state},
});

}  // namespace openpost::catalog

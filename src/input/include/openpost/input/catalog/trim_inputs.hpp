#pragma once
// $GENDAT inputs of static trim (manual Eqs. VI-18 to VI-26): rows of the deck schema (input_catalog.hpp).
// Points are in the body reference frame R (x aft, y right, z up, Eq. III-11), in the deck's
// length unit. docs/trim.md explains each.

#include <array>

#include "openpost/input/catalog/catalog_common.hpp"
#include "openpost/vehicle/coefficient_sum.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<std::string_view, 4> kTrimPlanes = {"NONE", "PITCH", "YAW", "BOTH"};
inline constexpr std::array<std::string_view, 2> kTrimModes = {"ENGINES", "FLAPS"};

inline constexpr auto kTrimInputs = std::to_array<InputSpec>({
    typed_input("TRIM", V::choice).one_of(kTrimPlanes).defaults("'NONE'")
        .about("trim", "static trim: balance the pitch moment, the yaw moment, or both, about the c.g. each step (Eq. VI-18)"),
    typed_input("TRIMOD", V::choice).one_of(kTrimModes).defaults("'ENGINES'")
        .about("trim", "what trims: the gimbal angles of the ENGTRM engines, or the flap deflections DELFP, DELFY (table arguments)"),
    typed_input("ENGTRM", V::logical).array(vehicle::kMaxEngines).defaults(".FALSE.")
        .about("trim", "engine i is a trimming engine: the trim sets its gimbal angles (Eqs. VI-21, VI-25)"),
    real_input("XENG", D::length).array(vehicle::kMaxEngines).defaults("0.0")
        .about("trim", "engine i: gimbal point in the body reference frame, x (aft)"),
    real_input("YENG", D::length).array(vehicle::kMaxEngines).defaults("0.0")
        .about("trim", "engine i: gimbal point in the body reference frame, y (right)"),
    real_input("ZENG", D::length).array(vehicle::kMaxEngines).defaults("0.0")
        .about("trim", "engine i: gimbal point in the body reference frame, z (up)"),
    real_input("XCG", D::length).about("trim", "centre of gravity in the body reference frame, x (aft), a constant"),
    real_input("YCG", D::length).about("trim", "centre of gravity in the body reference frame, y (right), a constant"),
    real_input("ZCG", D::length).about("trim", "centre of gravity in the body reference frame, z (up), a constant"),
    typed_input("XCGT", V::table_name).of(D::length)
        .about("trim", "c.g. x table (any arguments, e.g. WEIGHT), instead of XCG"),
    typed_input("YCGT", V::table_name).of(D::length).about("trim", "c.g. y table, instead of YCG"),
    typed_input("ZCGT", V::table_name).of(D::length).about("trim", "c.g. z table, instead of ZCG"),
    real_input("XREF", D::length).defaults("0.0")
        .about("trim", "aerodynamic moment reference point in the body reference frame, x (aft)"),
    real_input("YREF", D::length).defaults("0.0").about("trim", "aerodynamic moment reference point, y (right)"),
    real_input("ZREF", D::length).defaults("0.0").about("trim", "aerodynamic moment reference point, z (up)"),
    typed_input("CMT", V::table_name).of(D::dimensionless).array(vehicle::kMaxCoefficientTables)
        .about("trim", "pitching-moment coefficient tables C_M about the reference point, summed; moment q S LREF C_M (Eq. VI-19)"),
    typed_input("CLNT", V::table_name).of(D::dimensionless).array(vehicle::kMaxCoefficientTables)
        .about("trim", "yawing-moment coefficient tables C_n, summed (Eq. VI-23)"),
    real_input("TRIMLP", D::angle).above(0.0).at_most(90.0 * kDeg).defaults("90.0")
        .about("trim", "limit of the pitch trim: |gimbal angle| or |DELFP| at most this"),
    real_input("TRIMLY", D::angle).above(0.0).at_most(90.0 * kDeg).defaults("90.0")
        .about("trim", "limit of the yaw trim: |gimbal angle| or |DELFY| at most this"),
    real_input("TRIMTL").above(0.0).defaults("1.0E-10")
        .about("trim", "trim tolerance: |moment| at most TRIMTL times the sum of the magnitudes of its terms (each engine's, and q S l C_M, q S C_N Dx, q S C_A Dz)"),
    typed_input("TRIMIT", V::integer).at_least(1.0).defaults("20")
        .about("trim", "most iterations of the trim per evaluation"),
});

}  // namespace openpost::input::catalog

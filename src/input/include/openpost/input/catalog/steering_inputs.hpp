#pragma once
// $GENDAT inputs of steering (manual Eqs. V-40 to V-68): rows of the deck schema (input_catalog.hpp).
// docs/steering.md says how they combine. The channel inputs come in six sets, one per angle:
// ALP BET BNK (the aerodynamic angles) and ROL YAW PIT (the inertial or relative Euler angles,
// as STEER selects). ALPHA, BETA and BNKANG (input_catalog.hpp) are the constant terms of the
// aerodynamic channels too; ALPHAI, BETAI and BNKANI those of the same channels when they steer the
// inertial aerodynamic angles (STEER = 'AEROI').

#include <array>
#include <string_view>

#include "openpost/input/catalog/catalog_common.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<std::string_view, 5> kSteeringOptions = {"AERO", "INERTIAL", "RELATIVE", "RATES", "AEROI"};
inline constexpr std::array<std::string_view, 2> kLaunchLatitudeKinds = {"GEODETIC", "GEOCENTRIC"};
inline constexpr std::array<std::string_view, 4> kChannelLaws = {"POLY", "TABLE", "LINEAR", "FEEDBACK"};

inline constexpr auto kSteeringInputs = std::to_array<InputSpec>({
    typed_input("STEER", V::choice).one_of(kSteeringOptions).defaults("'AERO'")
        .about("steering", "what steers: the aerodynamic angles, the inertial Euler angles (from the launch frame), the relative Euler angles (from the geographic frame), body rates, or (AEROI) the inertial aerodynamic angles, about the inertial velocity, by the ALP BET BNK channels (OpenPOST name)"),
    real_input("LATL", D::angle).within(-90.0 * kDeg, 90.0 * kDeg).at(S::first_event)
        .about("steering", "latitude of the launch frame L, geodetic or geocentric as LATLTP says (default: the vehicle's at event 1, of that kind)"),
    typed_input("LATLTP", V::choice).one_of(kLaunchLatitudeKinds).defaults("'GEODETIC'").at(S::first_event)
        .about("steering", "what LATL is: GEODETIC puts x_L along the ellipsoid's normal (the local vertical), GEOCENTRIC along the geocentric radius of the launch point (manual p. III-3) (OpenPOST input)"),
    real_input("LONL", D::angle).at(S::first_event)
        .about("steering", "longitude of the launch frame L at event 1 (default: the vehicle's)"),
    real_input("AZL", D::angle).at(S::first_event).defaults("0.0")
        .about("steering", "azimuth of the launch frame's z axis, clockwise from North"),
    typed_input("ALPLAW", V::choice).one_of(kChannelLaws).defaults("'POLY'")
        .about("steering", "angle of attack channel: its law, a cubic polynomial (Eq. V-62), a table (V-63), piecewise-linear to a later event (V-64) or feedback (V-65)"),
    real_input("ALPPC", D::angle).array(4).coefficients_of("ALPPCV")
        .about("steering", "angle of attack: polynomial coefficients c0..c3 (Eq. V-62), deg per (deck unit of ALPPCV)^(i-1); c0 not set in the event's group is carried (the angle continues)"),
    typed_input("ALPPCV", V::variable).defaults("'TDURP'")
        .about("steering", "angle of attack: the argument of its polynomial"),
    typed_input("ALPTAB", V::table_name).of(D::angle)
        .about("steering", "angle of attack: the table that gives it (Eq. V-63), of any variables (its ARGS)"),
    real_input("ALPPLE")
        .about("steering", "angle of attack: the later event at which the piecewise-linear law reaches ALPPLV (Eq. V-64)"),
    real_input("ALPPLV", D::angle)
        .about("steering", "angle of attack: the value the piecewise-linear law reaches at event ALPPLE (Eq. V-64)"),
    typed_input("ALPFBV", V::variable)
        .about("steering", "angle of attack: the steering function F of its feedback law (Eq. V-65)"),
    typed_input("ALPFBR", V::variable)
        .about("steering", "angle of attack: the variable that is the rate of ALPFBV, for the rate term of Eq. V-65 (none: 0)"),
    real_input("ALPFBD").dimension_of("ALPFBV")
        .about("steering", "angle of attack: the desired value F_d of ALPFBV (Eq. V-65)"),
    real_input("ALPKD", D::angle)
        .about("steering", "angle of attack: displacement gain K_D of Eq. V-65, deg per deck unit of ALPFBV"),
    real_input("ALPKR", D::angle)
        .about("steering", "angle of attack: rate gain K_R of Eq. V-65, deg per (deck unit of ALPFBV per s)"),
    typed_input("BETLAW", V::choice).one_of(kChannelLaws).defaults("'POLY'")
        .about("steering", "sideslip angle channel: its law, a cubic polynomial (Eq. V-62), a table (V-63), piecewise-linear to a later event (V-64) or feedback (V-65)"),
    real_input("BETPC", D::angle).array(4).coefficients_of("BETPCV")
        .about("steering", "sideslip angle: polynomial coefficients c0..c3 (Eq. V-62), deg per (deck unit of BETPCV)^(i-1); c0 not set in the event's group is carried (the angle continues)"),
    typed_input("BETPCV", V::variable).defaults("'TDURP'")
        .about("steering", "sideslip angle: the argument of its polynomial"),
    typed_input("BETTAB", V::table_name).of(D::angle)
        .about("steering", "sideslip angle: the table that gives it (Eq. V-63), of any variables (its ARGS)"),
    real_input("BETPLE")
        .about("steering", "sideslip angle: the later event at which the piecewise-linear law reaches BETPLV (Eq. V-64)"),
    real_input("BETPLV", D::angle)
        .about("steering", "sideslip angle: the value the piecewise-linear law reaches at event BETPLE (Eq. V-64)"),
    typed_input("BETFBV", V::variable)
        .about("steering", "sideslip angle: the steering function F of its feedback law (Eq. V-65)"),
    typed_input("BETFBR", V::variable)
        .about("steering", "sideslip angle: the variable that is the rate of BETFBV, for the rate term of Eq. V-65 (none: 0)"),
    real_input("BETFBD").dimension_of("BETFBV")
        .about("steering", "sideslip angle: the desired value F_d of BETFBV (Eq. V-65)"),
    real_input("BETKD", D::angle)
        .about("steering", "sideslip angle: displacement gain K_D of Eq. V-65, deg per deck unit of BETFBV"),
    real_input("BETKR", D::angle)
        .about("steering", "sideslip angle: rate gain K_R of Eq. V-65, deg per (deck unit of BETFBV per s)"),
    typed_input("BNKLAW", V::choice).one_of(kChannelLaws).defaults("'POLY'")
        .about("steering", "bank angle channel: its law, a cubic polynomial (Eq. V-62), a table (V-63), piecewise-linear to a later event (V-64) or feedback (V-65)"),
    real_input("BNKPC", D::angle).array(4).coefficients_of("BNKPCV")
        .about("steering", "bank angle: polynomial coefficients c0..c3 (Eq. V-62), deg per (deck unit of BNKPCV)^(i-1); c0 not set in the event's group is carried (the angle continues)"),
    typed_input("BNKPCV", V::variable).defaults("'TDURP'")
        .about("steering", "bank angle: the argument of its polynomial"),
    typed_input("BNKTAB", V::table_name).of(D::angle)
        .about("steering", "bank angle: the table that gives it (Eq. V-63), of any variables (its ARGS)"),
    real_input("BNKPLE")
        .about("steering", "bank angle: the later event at which the piecewise-linear law reaches BNKPLV (Eq. V-64)"),
    real_input("BNKPLV", D::angle)
        .about("steering", "bank angle: the value the piecewise-linear law reaches at event BNKPLE (Eq. V-64)"),
    typed_input("BNKFBV", V::variable)
        .about("steering", "bank angle: the steering function F of its feedback law (Eq. V-65)"),
    typed_input("BNKFBR", V::variable)
        .about("steering", "bank angle: the variable that is the rate of BNKFBV, for the rate term of Eq. V-65 (none: 0)"),
    real_input("BNKFBD").dimension_of("BNKFBV")
        .about("steering", "bank angle: the desired value F_d of BNKFBV (Eq. V-65)"),
    real_input("BNKKD", D::angle)
        .about("steering", "bank angle: displacement gain K_D of Eq. V-65, deg per deck unit of BNKFBV"),
    real_input("BNKKR", D::angle)
        .about("steering", "bank angle: rate gain K_R of Eq. V-65, deg per (deck unit of BNKFBV per s)"),
    typed_input("ROLLAW", V::choice).one_of(kChannelLaws).defaults("'POLY'")
        .about("steering", "roll angle channel (inertial or relative Euler): its law, a cubic polynomial (Eq. V-62), a table (V-63), piecewise-linear to a later event (V-64) or feedback (V-65)"),
    real_input("ROLPC", D::angle).array(4).coefficients_of("ROLPCV")
        .about("steering", "roll angle: polynomial coefficients c0..c3 (Eq. V-62), deg per (deck unit of ROLPCV)^(i-1); c0 not set in the event's group is carried (the angle continues)"),
    typed_input("ROLPCV", V::variable).defaults("'TDURP'")
        .about("steering", "roll angle: the argument of its polynomial"),
    typed_input("ROLTAB", V::table_name).of(D::angle)
        .about("steering", "roll angle: the table that gives it (Eq. V-63), of any variables (its ARGS)"),
    real_input("ROLPLE")
        .about("steering", "roll angle: the later event at which the piecewise-linear law reaches ROLPLV (Eq. V-64)"),
    real_input("ROLPLV", D::angle)
        .about("steering", "roll angle: the value the piecewise-linear law reaches at event ROLPLE (Eq. V-64)"),
    typed_input("ROLFBV", V::variable)
        .about("steering", "roll angle: the steering function F of its feedback law (Eq. V-65)"),
    typed_input("ROLFBR", V::variable)
        .about("steering", "roll angle: the variable that is the rate of ROLFBV, for the rate term of Eq. V-65 (none: 0)"),
    real_input("ROLFBD").dimension_of("ROLFBV")
        .about("steering", "roll angle: the desired value F_d of ROLFBV (Eq. V-65)"),
    real_input("ROLKD", D::angle)
        .about("steering", "roll angle: displacement gain K_D of Eq. V-65, deg per deck unit of ROLFBV"),
    real_input("ROLKR", D::angle)
        .about("steering", "roll angle: rate gain K_R of Eq. V-65, deg per (deck unit of ROLFBV per s)"),
    typed_input("YAWLAW", V::choice).one_of(kChannelLaws).defaults("'POLY'")
        .about("steering", "yaw angle channel (inertial or relative Euler): its law, a cubic polynomial (Eq. V-62), a table (V-63), piecewise-linear to a later event (V-64) or feedback (V-65)"),
    real_input("YAWPC", D::angle).array(4).coefficients_of("YAWPCV")
        .about("steering", "yaw angle: polynomial coefficients c0..c3 (Eq. V-62), deg per (deck unit of YAWPCV)^(i-1); c0 not set in the event's group is carried (the angle continues)"),
    typed_input("YAWPCV", V::variable).defaults("'TDURP'")
        .about("steering", "yaw angle: the argument of its polynomial"),
    typed_input("YAWTAB", V::table_name).of(D::angle)
        .about("steering", "yaw angle: the table that gives it (Eq. V-63), of any variables (its ARGS)"),
    real_input("YAWPLE")
        .about("steering", "yaw angle: the later event at which the piecewise-linear law reaches YAWPLV (Eq. V-64)"),
    real_input("YAWPLV", D::angle)
        .about("steering", "yaw angle: the value the piecewise-linear law reaches at event YAWPLE (Eq. V-64)"),
    typed_input("YAWFBV", V::variable)
        .about("steering", "yaw angle: the steering function F of its feedback law (Eq. V-65)"),
    typed_input("YAWFBR", V::variable)
        .about("steering", "yaw angle: the variable that is the rate of YAWFBV, for the rate term of Eq. V-65 (none: 0)"),
    real_input("YAWFBD").dimension_of("YAWFBV")
        .about("steering", "yaw angle: the desired value F_d of YAWFBV (Eq. V-65)"),
    real_input("YAWKD", D::angle)
        .about("steering", "yaw angle: displacement gain K_D of Eq. V-65, deg per deck unit of YAWFBV"),
    real_input("YAWKR", D::angle)
        .about("steering", "yaw angle: rate gain K_R of Eq. V-65, deg per (deck unit of YAWFBV per s)"),
    typed_input("PITLAW", V::choice).one_of(kChannelLaws).defaults("'POLY'")
        .about("steering", "pitch angle channel (inertial or relative Euler): its law, a cubic polynomial (Eq. V-62), a table (V-63), piecewise-linear to a later event (V-64) or feedback (V-65)"),
    real_input("PITPC", D::angle).array(4).coefficients_of("PITPCV")
        .about("steering", "pitch angle: polynomial coefficients c0..c3 (Eq. V-62), deg per (deck unit of PITPCV)^(i-1); c0 not set in the event's group is carried (the angle continues)"),
    typed_input("PITPCV", V::variable).defaults("'TDURP'")
        .about("steering", "pitch angle: the argument of its polynomial"),
    typed_input("PITTAB", V::table_name).of(D::angle)
        .about("steering", "pitch angle: the table that gives it (Eq. V-63), of any variables (its ARGS)"),
    real_input("PITPLE")
        .about("steering", "pitch angle: the later event at which the piecewise-linear law reaches PITPLV (Eq. V-64)"),
    real_input("PITPLV", D::angle)
        .about("steering", "pitch angle: the value the piecewise-linear law reaches at event PITPLE (Eq. V-64)"),
    typed_input("PITFBV", V::variable)
        .about("steering", "pitch angle: the steering function F of its feedback law (Eq. V-65)"),
    typed_input("PITFBR", V::variable)
        .about("steering", "pitch angle: the variable that is the rate of PITFBV, for the rate term of Eq. V-65 (none: 0)"),
    real_input("PITFBD").dimension_of("PITFBV")
        .about("steering", "pitch angle: the desired value F_d of PITFBV (Eq. V-65)"),
    real_input("PITKD", D::angle)
        .about("steering", "pitch angle: displacement gain K_D of Eq. V-65, deg per deck unit of PITFBV"),
    real_input("PITKR", D::angle)
        .about("steering", "pitch angle: rate gain K_R of Eq. V-65, deg per (deck unit of PITFBV per s)"),
    real_input("WXPC", D::angular_rate).array(4).coefficients_of("WXPCV")
        .about("steering", "rate steering: coefficients of the body rate about the body x (roll) axis, deg/s per (deck unit of WXPCV)^(i-1) (OpenPOST name)"),
    typed_input("WXPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering: the argument of the x (roll) body-rate polynomial (OpenPOST name)"),
    real_input("WYPC", D::angular_rate).array(4).coefficients_of("WYPCV")
        .about("steering", "rate steering: coefficients of the body rate about the body y (pitch) axis, deg/s per (deck unit of WYPCV)^(i-1) (OpenPOST name)"),
    typed_input("WYPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering: the argument of the y (pitch) body-rate polynomial (OpenPOST name)"),
    real_input("WZPC", D::angular_rate).array(4).coefficients_of("WZPCV")
        .about("steering", "rate steering: coefficients of the body rate about the body z (yaw) axis, deg/s per (deck unit of WZPCV)^(i-1) (OpenPOST name)"),
    typed_input("WZPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering: the argument of the z (yaw) body-rate polynomial (OpenPOST name)"),
    typed_input("RATOPT", V::integer).within(1.0, 9.0).defaults("1")
        .about("steering", "rate steering option (Eqs. V-45 to V-55): 1 body rates WX WY WZ; 2 the aerodynamic angle rates ALPD BETD BNKD; 3 BNKD WY WZ; 4 WX ALPD WZ; 5 WX WY BETD; 6 BNKD ALPD WZ; 7 WX ALPD BETD; 8 BNKD WY BETD; 9 the relative Euler angle rates YAWD PITD ROLD (OpenPOST name)"),
    real_input("ALPDPC", D::angular_rate).array(4).coefficients_of("ALPDPCV")
        .about("steering", "rate steering (RATOPT): coefficients of the angle of attack rate polynomial, deg/s per (deck unit of ALPDPCV)^(i-1) (OpenPOST name)"),
    typed_input("ALPDPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering (RATOPT): the argument of the angle of attack rate polynomial (OpenPOST name)"),
    real_input("BETDPC", D::angular_rate).array(4).coefficients_of("BETDPCV")
        .about("steering", "rate steering (RATOPT): coefficients of the sideslip angle rate polynomial, deg/s per (deck unit of BETDPCV)^(i-1) (OpenPOST name)"),
    typed_input("BETDPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering (RATOPT): the argument of the sideslip angle rate polynomial (OpenPOST name)"),
    real_input("BNKDPC", D::angular_rate).array(4).coefficients_of("BNKDPCV")
        .about("steering", "rate steering (RATOPT): coefficients of the bank angle rate polynomial, deg/s per (deck unit of BNKDPCV)^(i-1) (OpenPOST name)"),
    typed_input("BNKDPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering (RATOPT): the argument of the bank angle rate polynomial (OpenPOST name)"),
    real_input("YAWDPC", D::angular_rate).array(4).coefficients_of("YAWDPCV")
        .about("steering", "rate steering (RATOPT): coefficients of the relative yaw angle rate polynomial, deg/s per (deck unit of YAWDPCV)^(i-1) (OpenPOST name)"),
    typed_input("YAWDPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering (RATOPT): the argument of the relative yaw angle rate polynomial (OpenPOST name)"),
    real_input("PITDPC", D::angular_rate).array(4).coefficients_of("PITDPCV")
        .about("steering", "rate steering (RATOPT): coefficients of the relative pitch angle rate polynomial, deg/s per (deck unit of PITDPCV)^(i-1) (OpenPOST name)"),
    typed_input("PITDPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering (RATOPT): the argument of the relative pitch angle rate polynomial (OpenPOST name)"),
    real_input("ROLDPC", D::angular_rate).array(4).coefficients_of("ROLDPCV")
        .about("steering", "rate steering (RATOPT): coefficients of the relative roll angle rate polynomial, deg/s per (deck unit of ROLDPCV)^(i-1) (OpenPOST name)"),
    typed_input("ROLDPCV", V::variable).defaults("'TDURP'")
        .about("steering", "rate steering (RATOPT): the argument of the relative roll angle rate polynomial (OpenPOST name)"),
    typed_input("GASTR", V::logical).defaults(".FALSE.")
        .about("steering", "generalized acceleration steering (Eqs. V-66 to V-68): solve each step for the controls GACTL that meet GAVAR(i) = GAVAL(i) (OpenPOST name)"),
    typed_input("GACTL", V::variable).array(3)
        .about("steering", "generalized acceleration steering: the controls, angles of the phase's STEER set (ALPHA BETA BNKANG, ROLI YAWI PITI or YAWR PITR ROLR) or the throttle ETA; their laws give the first guess (OpenPOST name)"),
    typed_input("GAVAR", V::variable).array(3)
        .about("steering", "generalized acceleration steering: the dependent variables y of the equations y - y_d = 0, computed from the forces (AXB AYB AZB ASM LIFT ...), as many as controls (OpenPOST name)"),
    real_input("GAVAL").array(3).dimension_of("GAVAR")
        .about("steering", "generalized acceleration steering: the desired values y_d of GAVAR(i) (OpenPOST name)"),
    real_input("GATOL").array(3).dimension_of("GAVAR").above(0.0)
        .about("steering", "generalized acceleration steering: equation i is met when |GAVAR(i) - GAVAL(i)| <= GATOL(i) (default 1e-6 in the deck unit of GAVAR(i)) (OpenPOST name)"),
    typed_input("GAITER", V::integer).at_least(1.0).defaults("20")
        .about("steering", "generalized acceleration steering: the most Newton iterations per evaluation (OpenPOST name)"),
    real_input("GAMIN").array(3).dimension_of("GACTL")
        .about("steering", "generalized acceleration steering: lower bound of control GACTL(i) (default: none for an angle, 0 for ETA) (OpenPOST name)"),
    real_input("GAMAX").array(3).dimension_of("GACTL")
        .about("steering", "generalized acceleration steering: upper bound of control GACTL(i) (default: none for an angle, 1 for ETA) (OpenPOST name)"),
});

}  // namespace openpost::input::catalog

#pragma once
// $GENDAT inputs of mass properties, propulsion, impulsive velocity additions and velocity losses
// (manual Sections V, VI and VII): rows of the deck schema (input_catalog.hpp). Engine inputs are
// arrays indexed by engine, TVAC(2) = ... for engine 2. docs/propulsion.md explains each.

#include <array>

#include "openpost/input/catalog/catalog_common.hpp"
#include "openpost/vehicle/propulsion.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<std::string_view, 2> kEngineModes = {"ROCKET", "JET"};
inline constexpr std::array<std::string_view, 3> kPropellantJettison = {"NONE", "NOW", "EVENT"};
inline constexpr std::array<std::string_view, 2> kVelocityLossFrames = {"INERTIAL", "RELATIVE"};
inline constexpr std::size_t kMaxEngines = vehicle::kMaxEngines;

inline constexpr auto kPropulsionInputs = std::to_array<InputSpec>({
    // ---- mass properties (Eqs. V-1 to V-5) ------------------------------------------------------
    real_input("WPROPI", D::force).at_least(0.0)
        .about("mass", "weight of propellant loaded in the stage at this event, W_P (WPROP = WPROPI - WELCON, Eq. V-3)"),
    real_input("WPC0", D::force).at(S::event)
        .about("mass", "weight of propellant consumed at the start of the phase, W_C0 of Eq. V-4 (default: carried across the event; 0 where WPROPI is set)"),
    real_input("WJETT", D::force).at_least(0.0).at(S::event)
        .about("mass", "weight jettisoned at this event, W_jett of Eq. V-2"),
    typed_input("MFRACT", V::table_name).of(D::dimensionless).at(S::event)
        .about("mass", "mass-fraction table: jettison W_jett = W_P (1/lambda - 1) with W_P the propellant loaded (Eq. V-5), instead of WJETT"),
    typed_input("JETPRP", V::choice).one_of(kPropellantJettison).at(S::event).defaults("'NONE'")
        .about("mass", "jettison propellant at this event (Eq. V-2): none, the propellant remaining NOW, or that remaining at event JETPEV"),
    real_input("JETPEV").at(S::event)
        .about("mass", "JETPRP = 'EVENT': the earlier event whose propellant remaining is jettisoned"),
    // ---- propulsion (Eqs. V-6 to V-13) -----------------------------------------------------------
    typed_input("ENGMOD", V::choice).one_of(kEngineModes).array(kMaxEngines).defaults("'ROCKET'")
        .about("propulsion", "mode of engine i: rocket (Eqs. V-6 to V-8) or jet (Eqs. V-10 to V-12)"),
    typed_input("ENGON", V::logical).array(kMaxEngines).defaults(".TRUE.")
        .about("propulsion", "engine i is on in this phase (an engine exists once its thrust data are given)"),
    real_input("TVAC", D::force).at_least(0.0).array(kMaxEngines)
        .about("propulsion", "rocket engine i: vacuum thrust, a constant"),
    typed_input("TVACT", V::table_name).of(D::force).array(kMaxEngines)
        .about("propulsion", "rocket engine i: vacuum thrust table (any arguments: TDURP, TIME, ...)"),
    real_input("ISPV", D::time).above(0.0).array(kMaxEngines)
        .about("propulsion", "rocket engine i: vacuum specific impulse (s); weight flow eta T_vac / ISPV (Eq. V-8)"),
    typed_input("WDOTT", V::table_name).of(D::force_rate).array(kMaxEngines)
        .about("propulsion", "rocket engine i: weight flow-rate table at full throttle, instead of ISPV"),
    real_input("AE", D::area).at_least(0.0).array(kMaxEngines).defaults("0.0")
        .about("propulsion", "rocket engine i: nozzle exit area; thrust eta T_vac - AE p (Eq. V-6)"),
    typed_input("TJT", V::table_name).of(D::force).array(kMaxEngines)
        .about("propulsion", "jet engine i: corrected thrust T/delta table, delta = p/p_SL (typically of MACH) (Eqs. V-10, V-11)"),
    typed_input("WDJT", V::table_name).of(D::force_rate).array(kMaxEngines)
        .about("propulsion", "jet engine i: corrected weight-flow W_dot/(delta sqrt(theta)) table, theta = T/T_SL (Eq. V-12)"),
    real_input("ENGIP", D::angle).array(kMaxEngines).defaults("0.0")
        .about("propulsion", "engine i: thrust incidence (gimbal) angle in pitch, i_p: positive towards +z_B (Eq. V-13)"),
    real_input("ENGIY", D::angle).array(kMaxEngines).defaults("0.0")
        .about("propulsion", "engine i: thrust incidence (gimbal) angle in yaw, i_y: positive towards +y_B (Eq. V-13)"),
    real_input("ETA").at_least(0.0).defaults("1.0")
        .about("propulsion", "throttle setting eta, multiplying every engine's vacuum thrust and flow (Eqs. V-6, V-8)"),
    typed_input("ETAT", V::table_name).of(D::dimensionless)
        .about("propulsion", "throttle table (any arguments), instead of ETA"),
    real_input("THRSCL").above(0.0).defaults("1.0")
        .about("propulsion", "thrust scale factor at constant Isp: multiplies every engine's vacuum thrust (a jet's thrust) and its flow; not the back-pressure A_E p (OpenPOST input)"),
    real_input("ISPSCL").above(0.0).defaults("1.0")
        .about("propulsion", "specific impulse scale factor at constant thrust: divides every engine's flow (OpenPOST input)"),
    // ---- instantaneous velocity additions (Eqs. VI-15 to VI-17) -----------------------------------
    real_input("DELV", D::speed).at_least(0.0).at(S::event)
        .about("impulse", "velocity added at this event along the thrust direction; its propellant from the rocket equation (Eq. VI-16)"),
    real_input("WPDELV", D::force).at_least(0.0).at(S::event)
        .about("impulse", "propellant weight burnt in an impulse at this event; the velocity from the rocket equation (Eq. VI-15), instead of DELV"),
    real_input("ISPDV", D::time).above(0.0).at(S::event)
        .about("impulse", "specific impulse of the impulse at this event (s)"),
    real_input("DVINCP", D::angle).defaults("0.0").at(S::event)
        .about("impulse", "pitch incidence of the impulse from the body x axis, positive towards +z_B (Eq. VI-17)"),
    real_input("DVINCY", D::angle).defaults("0.0").at(S::event)
        .about("impulse", "yaw incidence of the impulse from the body x axis, positive towards +y_B (Eq. VI-17)"),
    // ---- velocity losses and margin (Eqs. VII-28 to VII-30) ---------------------------------------
    typed_input("VLOSS", V::choice).one_of(kVelocityLossFrames).at(S::first_event).defaults("'INERTIAL'")
        .about("velocity losses", "velocity losses along the inertial velocity (orbital problems) or the atmosphere-relative one (Eq. VII-28)"),
    real_input("DVMPCT").at_least(0.0).defaults("0.0")
        .about("velocity losses", "velocity margin required, in percent of the ideal velocity VIDEAL (Eq. VII-30)"),
});

}  // namespace openpost::input::catalog

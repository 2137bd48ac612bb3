#pragma once
// Output variables of mass properties, propulsion, impulsive velocity additions and velocity
// losses (manual Sections V, VI and VII): rows of the variable dictionary (variable_catalog.hpp).

#include <array>

#include "openpost/core/variable_info.hpp"

namespace openpost::catalog {

inline constexpr auto kPropulsionVariables = std::to_array<VariableInfo>({
    // mass properties
    {"WELCON", Dimension::force, "vehicle", "weight of propellant consumed since it was loaded (WPROPI), W_PC of Eq. V-4", ComputedAt::forces},
    {"WJETTM", Dimension::force, "vehicle", "weight jettisoned at the last event, W_jett (Eq. V-2)", ComputedAt::forces},
    // propulsion
    {"ETA", Dimension::dimensionless, "propulsion", "throttle setting", ComputedAt::forces},
    {"TVAC", Dimension::force, "propulsion", "vacuum thrust of the rocket engines, eta sum T_vac", ComputedAt::forces},
    {"FTXB", Dimension::force, "propulsion", "thrust force in the body frame, X component (Eq. V-13)", ComputedAt::forces},
    {"FTYB", Dimension::force, "propulsion", "thrust force in the body frame, Y component", ComputedAt::forces},
    {"FTZB", Dimension::force, "propulsion", "thrust force in the body frame, Z component", ComputedAt::forces},
    {"ISP", Dimension::time, "propulsion", "delivered specific impulse, THRUST / -WDOT (OpenPOST name)", ComputedAt::forces},
    {"ISPV", Dimension::time, "propulsion", "vacuum specific impulse of the engines burning, TVAC / -WDOT", ComputedAt::forces},
    // impulsive velocity additions (Eqs. VI-15 to VI-17)
    {"DVIMP", Dimension::speed, "propulsion", "impulsive velocity addition at the last event (OpenPOST name)", ComputedAt::forces},
    {"WPIMP", Dimension::force, "propulsion", "propellant weight of the impulse at the last event (OpenPOST name)", ComputedAt::forces},
    // velocity losses and margin (Eqs. VII-28 to VII-30)
    {"VIDEAL", Dimension::speed, "velocity losses", "ideal velocity, the integral of eta T_vac / m", ComputedAt::forces},
    {"TVLR", Dimension::speed, "velocity losses", "thrust-vector loss, the integral of (THRUST - T . u) / m (OpenPOST name)", ComputedAt::forces},
    {"DLR", Dimension::speed, "velocity losses", "aerodynamic loss, minus the integral of F_A . u / m", ComputedAt::forces},
    {"GLR", Dimension::speed, "velocity losses", "gravity loss, minus the integral of g . u", ComputedAt::forces},
    {"ATLR", Dimension::speed, "velocity losses", "atmospheric pressure (back-pressure) loss, the integral of sum A_E p / m", ComputedAt::forces},
    {"DVLOSS", Dimension::speed, "velocity losses", "change of speed since event 1 from the losses, VIDEAL - TVLR - DLR - GLR - ATLR (OpenPOST name)", ComputedAt::forces},
    {"DVMAR", Dimension::speed, "velocity losses", "velocity margin, g0 ISPV ln(WEIGHT / (WEIGHT - WPROP)) (Eq. VII-29)", ComputedAt::late},
    {"DVREQ", Dimension::speed, "velocity losses", "velocity margin required, DVMPCT percent of VIDEAL (OpenPOST name)", ComputedAt::late},
    {"DVEXC", Dimension::speed, "velocity losses", "excess velocity, DVMAR - DVREQ (Eq. VII-30) (OpenPOST name)", ComputedAt::late},
});

}  // namespace openpost::catalog

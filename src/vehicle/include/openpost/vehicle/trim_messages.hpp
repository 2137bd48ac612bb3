#pragma once
// The static-trim message catalog (STYLE.md P10). Identifiers are stable: tests and users rely on
// them. Each format's arguments are listed beside it; `all_messages` feeds docs/messages.md.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::vehicle::trim_messages {

// {0} trim option (TRIM), {1} setting, {2} value, {3} what is required
inline constexpr MessageSpec setting_invalid{
    "TRIM_SETTING_INVALID", Severity::error, "TRIM = '{0}': {1} = {2} is invalid; it must be {3}"};

// {0} trim option
inline constexpr MessageSpec geometry_missing{
    "TRIM_GEOMETRY_MISSING", Severity::error,
    "TRIM = '{0}' balances the moments about the centre of gravity, but none is given: set XCG, YCG, "
    "ZCG (or the tables XCGT, YCGT, ZCGT) in the body reference frame (x aft, y right, z up)"};

// {0} trim option
inline constexpr MessageSpec no_trimming_engine{
    "TRIM_NO_TRIMMING_ENGINE", Severity::error,
    "TRIM = '{0}' with TRIMOD = 'ENGINES', but no engine that is on trims: set ENGTRM(i) = .TRUE. "
    "for the gimballed engines"};

// {0} trim option
inline constexpr MessageSpec flaps_without_aerodynamics{
    "TRIM_FLAPS_WITHOUT_AERODYNAMICS", Severity::error,
    "TRIM = '{0}' with TRIMOD = 'FLAPS' needs aerodynamics (AERO = 'LIFTDRAG' or 'AXIALNORMAL')"};

// {0} plane (pitch, yaw), {1} deflection variable (DELFP, DELFY), {2} moment-table input (CMT, CLNT)
inline constexpr MessageSpec deflection_unused{
    "TRIM_DEFLECTION_UNUSED", Severity::error,
    "flap trim in {0} sets {1}, but no aerodynamic table takes it (as ARGS or MULT): give {2} a table "
    "of {1}"};

// {0} table input, {1} the trim output it reads
inline constexpr MessageSpec table_reads_trim{
    "TRIM_TABLE_READS_TRIM", Severity::error,
    "{0}: a table takes {1}, which static trim computes from the tables themselves; only the "
    "aerodynamic coefficient tables may take the flap deflections DELFP, DELFY"};

// {0} plane, {1} residual moment (N m), {2} the control, {3} its value (deg), {4} limit (deg), {5} iterations
inline constexpr MessageSpec limit_reached{
    "TRIM_LIMIT_REACHED", Severity::error,
    "static trim in {0} failed: the residual {0} moment is {1} N m with the {2} at its limit "
    "{3} deg (TRIMLP/TRIMLY = {4} deg) after {5} iterations"};

// {0} plane, {1} residual moment (N m), {2} the control, {3} its value (deg), {4} limit (deg), {5} iterations
inline constexpr MessageSpec not_converged{
    "TRIM_NOT_CONVERGED", Severity::error,
    "static trim in {0} failed: the residual {0} moment is still {1} N m with the {2} at {3} deg "
    "(limit {4} deg) after {5} iterations (TRIMIT)"};

// {0} plane, {1} residual moment (N m), {2} the control, {3} its value (deg), {4} limit (deg)
inline constexpr MessageSpec no_authority{
    "TRIM_NO_AUTHORITY", Severity::error,
    "static trim in {0} failed: the {2} at {3} deg (limit {4} deg) does not change the {0} moment, "
    "whose residual is {1} N m (no thrust or lever arm on the trimming engines, or flap tables flat "
    "in the deflection)"};

inline constexpr std::array all_messages{
    setting_invalid,   geometry_missing, no_trimming_engine, flaps_without_aerodynamics, deflection_unused,
    table_reads_trim,  limit_reached,    not_converged,      no_authority,
};

}  // namespace openpost::vehicle::trim_messages

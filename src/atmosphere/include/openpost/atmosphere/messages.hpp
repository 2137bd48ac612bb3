#pragma once
// The atmosphere domain's message catalog (STYLE.md P10). Identifiers are stable: tests and
// users rely on them. Each format's arguments are listed beside it.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::atmosphere::messages {

// {0} deck name of the model or wind option, {1} setting, {2} value, {3} what is required
inline constexpr MessageSpec setting_invalid{
    "ATMOSPHERE_SETTING_INVALID", Severity::error, "{0}: {1} = {2} is invalid; it must be {3}"};

// {0} name given
inline constexpr MessageSpec name_unknown{
    "ATMOSPHERE_NAME_UNKNOWN", Severity::error, "unknown atmosphere model '{0}'"};

// {0} wind option, {1} the missing table's role
inline constexpr MessageSpec wind_table_missing{
    "WIND_TABLE_MISSING", Severity::error, "{0} winds need a {1} table"};

// {0} table, {1} its argument, {2} the other table, {3} that table's argument
inline constexpr MessageSpec wind_argument_mismatch{
    "WIND_ARGUMENT_MISMATCH", Severity::error,
    "wind table '{0}' takes '{1}' but wind table '{2}' takes '{3}'; all wind tables share one argument"};

// {0} model (ATMOS), {1} altitude (m), {2} floor (m), {3} ceiling (m)
inline constexpr MessageSpec altitude_out_of_range{
    "ATMOSPHERE_ALTITUDE_OUT_OF_RANGE", Severity::error,
    "atmosphere '{0}': altitude ALTITO = {1} m is outside the model's range [{2}, {3}] m (ATMOUT = 'ERROR')"};

inline constexpr std::array all_messages{setting_invalid, name_unknown, wind_table_missing, wind_argument_mismatch,
                                         altitude_out_of_range};

}  // namespace openpost::atmosphere::messages

#pragma once
// The vehicle domain's message catalog (STYLE.md P10). Identifiers are stable: tests and users
// rely on them. Each format's arguments are listed beside it; `all_messages` feeds docs/messages.md.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::vehicle::messages {

// {0} coefficient (deck input, e.g. CDT), {1} number of tables given, {2} the limit
inline constexpr MessageSpec aero_too_many_tables{
    "AERO_TOO_MANY_TABLES", Severity::error, "{0} sums {1} tables; a coefficient takes at most {2}"};

// {0} coefficient, {1} 1-based table index, {2} table, {3} number of breakpoint lists
inline constexpr MessageSpec aero_table_arguments_missing{
    "AERO_TABLE_ARGUMENTS_MISSING", Severity::error,
    "{0}({1}): table '{2}' names no argument variables (ARGS) for its {3} breakpoint lists"};

// {0} coefficient, {1} 1-based table index, {2} table, {3} argument name
inline constexpr MessageSpec aero_table_argument_unknown{
    "AERO_TABLE_ARGUMENT_UNKNOWN", Severity::error,
    "{0}({1}): table '{2}' takes '{3}', which is not a variable of the dictionary"};

// {0} coefficient, {1} 1-based table index, {2} table, {3} multiplier name
inline constexpr MessageSpec aero_table_multiplier_unknown{
    "AERO_TABLE_MULTIPLIER_UNKNOWN", Severity::error,
    "{0}({1}): table '{2}' is multiplied by '{3}', which is not a variable of the dictionary"};

// {0} aerodynamic form (AERO), {1} setting, {2} value, {3} what is required
inline constexpr MessageSpec aero_setting_invalid{
    "AERO_SETTING_INVALID", Severity::error, "AERO = '{0}': {1} = {2} is invalid; it must be {3}"};

// {0} engine number, {1} engine kind, {2} what is missing
inline constexpr MessageSpec engine_data_missing{
    "PROPULSION_ENGINE_DATA_MISSING", Severity::error, "engine {0} ({1}) is on but has no {2}"};

// {0} engine number, {1} the constant input, {2} the table input
inline constexpr MessageSpec engine_data_conflict{
    "PROPULSION_ENGINE_DATA_CONFLICT", Severity::error,
    "engine {0} has both {1} and {2}: give the constant or the table, not both"};

// {0} engine number, {1} input, {2} value, {3} what is required
inline constexpr MessageSpec engine_setting_invalid{
    "PROPULSION_SETTING_INVALID", Severity::error, "engine {0}: {1} = {2} is invalid; it must be {3}"};

// {0} input (THRSCL or ISPSCL), {1} value
inline constexpr MessageSpec propulsion_scale_invalid{
    "PROPULSION_SCALE_INVALID", Severity::error, "{0} = {1} is invalid; it must be finite and > 0"};

inline constexpr std::array all_messages{
    aero_too_many_tables,          aero_table_arguments_missing, aero_table_argument_unknown,
    aero_table_multiplier_unknown, aero_setting_invalid,         engine_data_missing,
    engine_data_conflict,          engine_setting_invalid,       propulsion_scale_invalid,
};

}  // namespace openpost::vehicle::messages

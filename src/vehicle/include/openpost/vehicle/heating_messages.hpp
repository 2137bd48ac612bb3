#pragma once
// The aeroheating message catalog (STYLE.md P10). Identifiers are stable: tests and users rely on
// them. Each format's arguments are listed beside it; `all_messages` feeds docs/messages.md.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::vehicle::heating_messages {

// {0} heating option (HEATOP), {1} setting, {2} value, {3} what is required
inline constexpr MessageSpec setting_invalid{
    "HEAT_SETTING_INVALID", Severity::error, "HEATOP = '{0}': {1} = {2} is invalid; it must be {3}"};

// {0} heating option, {1} the table input it needs
inline constexpr MessageSpec table_missing{
    "HEAT_TABLE_MISSING", Severity::error, "HEATOP = '{0}' computes the heat rate from tables, but {1} names none"};

// {0} table input (HEATT or HFACT), {1} the variable it reads
inline constexpr MessageSpec table_reads_heating{
    "HEAT_TABLE_READS_HEATING", Severity::error,
    "{0}: a heating table takes {1}, which the heating itself computes; it may take any variable but "
    "the heating outputs"};

// {0} heating option
inline constexpr MessageSpec constants_unconfirmed{
    "HEAT_CONSTANTS_UNCONFIRMED", Severity::warning,
    "HEATOP = '{0}': the curve-fit coefficients of Eqs. V-27 to V-29 are read from a poor OCR of the "
    "manual and could not be confirmed (docs/heating.md); treat its heat rates as unverified"};

inline constexpr std::array all_messages{setting_invalid, table_missing, table_reads_heating, constants_unconfirmed};

}  // namespace openpost::vehicle::heating_messages

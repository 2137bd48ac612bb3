#pragma once
// The math domain's message catalog (STYLE.md P10). Identifiers are stable: tests and users rely
// on them. Each format's arguments are listed beside it; `all_messages` feeds docs/messages.md.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::math::messages {

// (none)
inline constexpr MessageSpec table_name_missing{
    "TABLE_NAME_MISSING", Severity::error, "a table has no NAME"};

// {0} table, {1} number of breakpoint lists
inline constexpr MessageSpec table_dimension_unsupported{
    "TABLE_DIMENSION_UNSUPPORTED", Severity::error,
    "table '{0}' has breakpoints for {1} arguments; a table takes 1 to 3"};

// {0} table, {1} number of breakpoint lists, {2} number of arguments the table type takes
inline constexpr MessageSpec table_dimension_mismatch{
    "TABLE_DIMENSION_MISMATCH", Severity::error,
    "table '{0}' has breakpoints for {1} arguments where {2} are needed"};

// {0} table, {1} number of argument names, {2} number of breakpoint lists
inline constexpr MessageSpec table_argument_names_mismatch{
    "TABLE_ARGUMENT_NAMES_MISMATCH", Severity::error,
    "table '{0}' names {1} arguments (ARGS) but has breakpoints for {2}"};

// {0} table, {1} axis letter, {2} argument name
inline constexpr MessageSpec table_axis_empty{
    "TABLE_AXIS_EMPTY", Severity::error,
    "table '{0}' has no breakpoints {1} for argument '{2}'"};

// {0} table, {1} axis letter, {2} 1-based index, {3} value
inline constexpr MessageSpec table_breakpoint_not_finite{
    "TABLE_BREAKPOINT_NOT_FINITE", Severity::error,
    "table '{0}': breakpoint {1}({2}) = {3} is not a finite number"};

// {0} table, {1} axis letter, {2} index, {3} value, {4} index of the breakpoint before, {5} its value
inline constexpr MessageSpec table_breakpoints_not_increasing{
    "TABLE_BREAKPOINTS_NOT_INCREASING", Severity::error,
    "table '{0}': breakpoint {1}({2}) = {3} is less than {1}({4}) = {5} before it"};

// {0} table, {1} axis letter, {2} index, {3} value, {4} index of the equal breakpoint before
inline constexpr MessageSpec table_breakpoint_repeated{
    "TABLE_BREAKPOINT_REPEATED", Severity::error,
    "table '{0}': breakpoint {1}({2}) = {3} repeats {1}({4})"};

// {0} table, {1} number of values, {2} breakpoint counts ("3 x 4"), {3} product
inline constexpr MessageSpec table_value_count_mismatch{
    "TABLE_VALUE_COUNT_MISMATCH", Severity::error,
    "table '{0}' has {1} values F but its {2} breakpoints need {3}"};

// {0} table, {1} 1-based index into F, {2} grid position (" at X(1), Y(2)" or empty), {3} value
inline constexpr MessageSpec table_value_not_finite{
    "TABLE_VALUE_NOT_FINITE", Severity::error,
    "table '{0}': value F({1}){2} = {3} is not a finite number"};

// {0} table, {1} value
inline constexpr MessageSpec table_multiplier_not_finite{
    "TABLE_MULTIPLIER_NOT_FINITE", Severity::error,
    "table '{0}': multiplier MULT = {1} is not a finite number"};

// {0} table, {1} argument name, {2} value, {3} first breakpoint, {4} last breakpoint (in the
// argument's deck unit), {5} " " and that unit's symbol, or nothing
inline constexpr MessageSpec table_argument_out_of_range{
    "TABLE_ARGUMENT_OUT_OF_RANGE", Severity::error,
    "table '{0}': argument {1} = {2}{5} is outside the table's range [{3}, {4}]{5}"};

inline constexpr std::array all_messages{
    table_name_missing,          table_dimension_unsupported, table_dimension_mismatch,
    table_argument_names_mismatch, table_axis_empty,          table_breakpoint_not_finite,
    table_breakpoints_not_increasing, table_breakpoint_repeated, table_value_count_mismatch,
    table_value_not_finite,      table_multiplier_not_finite, table_argument_out_of_range,
};

}  // namespace openpost::math::messages

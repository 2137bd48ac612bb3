#pragma once
// The simulation's message catalog (STYLE.md P10): what stops a trajectory, always with the
// phase (the event that started it), the time and the cause. Identifiers are stable.

#include <array>
#include <string>

#include <fmt/format.h>

#include "openpost/core/diagnostic.hpp"

namespace openpost::sim::messages {

// An event number or a limit as the messages show it: the shortest text that reads back (100, 2.5).
[[nodiscard]] inline std::string number_text(double value) { return fmt::format("{}", value); }

// The text of the first error among `problems`, for a message that quotes its cause.
[[nodiscard]] inline std::string first_error_text(const Diagnostics& problems) {
  for (const Diagnostic& d : problems.items())
    if (d.severity == Severity::error) return format_diagnostic(d);
  return "unknown problem";
}

// {0} MAXTIM, ALTMAX or ALTMIN, {1} the variable, {2} the limit (SI), {3} phase's event,
// {4} t at the start of the step, {5} t at its end, {6} evaluations
inline constexpr MessageSpec abort_not_located{
    "SIM_ABORT_NOT_LOCATED", Severity::error,
    "the pseudo-abort {0} ({1} = {2}) could not be located in the phase of event {3} inside the "
    "step from t = {4} s to {5} s after {6} evaluations"};

// {0} phase's event, {1} t (s), {2} the cause (a diagnostic's text)
inline constexpr MessageSpec step_failed{
    "SIM_STEP_FAILED", Severity::error,
    "the trajectory stopped in the phase of event {0} at t = {1} s: {2}"};

// {0} the event, {1} t (s), {2} the cause
inline constexpr MessageSpec phase_not_built{
    "SIM_PHASE_NOT_BUILT", Severity::error,
    "event {0} occurred at t = {1} s, but the phase it starts cannot be set up: {2}"};

// {0} the cause
inline constexpr MessageSpec initial_state{
    "SIM_INITIAL_STATE", Severity::error, "the initial state cannot be formed: {0}"};

// {0} phase's event, {1} t (s), {2} the final event number (FESN)
inline constexpr MessageSpec no_event_left{
    "SIM_NO_EVENT_LEFT", Severity::error,
    "in the phase of event {0} at t = {1} s no event is left that could end the trajectory, and "
    "the final event {2} has not occurred: add an event, or check the event types"};

// {0} phase's event, {1} t (s), {2} step limit
inline constexpr MessageSpec too_many_steps{
    "SIM_TOO_MANY_STEPS", Severity::error,
    "the phase of event {0} reached t = {1} s after {2} steps without its next event: the event "
    "is probably never reached (check CRITR and VALUE, or set MAXTIM)"};

// {0} phase's event, {1} t (s), {2} row limit
inline constexpr MessageSpec too_many_rows{
    "SIM_TOO_MANY_ROWS", Severity::error,
    "the trajectory stopped in the phase of event {0} at t = {1} s after {2} rows of trajectory.csv, the "
    "most a run writes: is the print interval PRNC much smaller than meant?"};

// {0} phase's event, {1} t (s), {2} step limit of the whole flight
inline constexpr MessageSpec too_many_steps_in_flight{
    "SIM_TOO_MANY_STEPS_IN_FLIGHT", Severity::error,
    "the flight reached t = {1} s in the phase of event {0} after {2} steps, the most it may take in all"};

// {0} the variable, {1} phase's event, {2} the reader, {3} why
inline constexpr MessageSpec derivative_reads_auxiliary{
    "SIM_MODEL_READS_LATE_OUTPUT", Severity::error,
    "{0} cannot be read in the phase of event {1} by {2}: {3}"};

// {0} phase's event, {1} what the phase has that two-body motion leaves out
inline constexpr MessageSpec laplace_not_coasting{
    "SIM_LAPLACE_NOT_COASTING", Severity::error,
    "INTEG = 'LAPLACE' in the phase of event {0} flies two-body motion (Eqs. VI-27 to VI-31), but "
    "the phase has {1}: use it for unpowered flight without aerodynamics under GRAV = 'POINT', "
    "or ENCKE for small perturbations"};

// {0} table, {1} its argument or multiplier, {2} phase's event
inline constexpr MessageSpec table_reads_forces{
    "SIM_TABLE_READS_FORCES", Severity::error,
    "table '{0}' takes {1}, which is computed from the aerodynamic and engine tables themselves "
    "(phase of event {2}): an aerodynamic, engine or throttle table may take any variable but the "
    "forces and accelerations"};

// {0} the event, {1} t (s), {2} what is wrong
inline constexpr MessageSpec mass_change_invalid{
    "SIM_MASS_CHANGE_INVALID", Severity::error,
    "the mass change or impulse at event {0} (t = {1} s) is impossible: {2}"};

// {0} phase's event, {1} t (s), {2} the event
inline constexpr MessageSpec no_transition{
    "SIM_NO_TRANSITION", Severity::error,
    "in the phase of event {0} at t = {1} s event {2} occurred, but the flight's settings do not say which phase "
    "it starts there (FlightSettings::transitions)"};

// {0} phase's event, {1} t (s), {2} what is not physical
inline constexpr MessageSpec state_not_physical{
    "SIM_STATE_NOT_PHYSICAL", Severity::error,
    "the trajectory stopped in the phase of event {0} at t = {1} s: the state left every physical bound ({2}): "
    "the step (DT) is too large for the forces, or the trajectory runs through the planet (add an ALTMIN)"};

// {0} the limit, {1} t (s), {2} phase's event
inline constexpr MessageSpec too_many_events_at_once{
    "SIM_TOO_MANY_EVENTS_AT_ONCE", Severity::error,
    "more than {0} events occurred at t = {1} s (in the phase of event {2}) without time advancing: a repeating "
    "event with REPINC = 0, or events whose criteria are all met at that instant (check REPINC, VALUE and CRTOL)"};

inline constexpr std::array all_messages{
    abort_not_located, step_failed, phase_not_built, initial_state, no_event_left, too_many_steps, too_many_rows,
    too_many_steps_in_flight, table_reads_forces, derivative_reads_auxiliary, laplace_not_coasting, mass_change_invalid,
    no_transition, too_many_events_at_once,
    state_not_physical,
};

}  // namespace openpost::sim::messages

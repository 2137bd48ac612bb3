#pragma once
// The steering set-up's message catalog (STYLE.md P10): a phase whose steering inputs do not
// make a law. Every message names the phase (the event that starts it). Identifiers are stable.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::sim::messages {

// {0} the input as written (PITPC(2)), {1} phase's event, {2} why it has no use
inline constexpr MessageSpec steering_input_unused{
    "SIM_STEERING_INPUT_UNUSED", Severity::error,
    "{0} is set in the group of event {1}, but {2}"};

// {0} the channel (pitch angle), {1} phase's event, {2} its law, {3} the input it needs
inline constexpr MessageSpec steering_input_missing{
    "SIM_STEERING_INPUT_MISSING", Severity::error,
    "the {0} of the phase of event {1} is steered by {2}, which needs {3}"};

// {0} the input, {1} the variable, {2} phase's event
inline constexpr MessageSpec steering_reads_late_variable{
    "SIM_STEERING_READS_LATE_VARIABLE", Severity::error,
    "steering input {0} takes {1}, which is computed after the attitude (phase of event {2}): a "
    "steering law may take time, position, velocity, air data, mass and weight, orbit and range "
    "variables and user integrals"};

// {0} the input (PITPLE), {1} its value, {2} phase's event
inline constexpr MessageSpec steering_event_not_later{
    "SIM_STEERING_EVENT_NOT_LATER", Severity::error,
    "{0} = {1} in the phase of event {2} must name a later event of the deck that has a criterion "
    "(CRITR and VALUE)"};

// {0} phase's event, {1} the criterion's value (SI), {2} the criterion
inline constexpr MessageSpec steering_event_already_met{
    "SIM_STEERING_EVENT_ALREADY_MET", Severity::error,
    "a piecewise-linear law of the phase of event {0} has no slope: the criterion {2} of its "
    "designated event is already at the event's value ({1}) when the phase starts"};

// {0} phase's event, {1} controls (GACTL) given, {2} equations (GAVAR) given
inline constexpr MessageSpec steering_not_square{
    "SIM_STEERING_NOT_SQUARE", Severity::error,
    "generalized acceleration steering (GASTR) in the phase of event {0} has {1} controls (GACTL) and {2} "
    "equations (GAVAR): give as many of each, 1 to 3, from element 1 on"};

// {0} the input as written (GACTL(2)), {1} its value, {2} phase's event, {3} what the controls may be
inline constexpr MessageSpec steering_control_invalid{
    "SIM_STEERING_CONTROL_INVALID", Severity::error,
    "{0} = '{1}' in the phase of event {2} is not a control of generalized acceleration steering: {3}"};

// {0} the input as written (GAVAR(1)), {1} its value, {2} phase's event
inline constexpr MessageSpec steering_equation_invalid{
    "SIM_STEERING_EQUATION_INVALID", Severity::error,
    "{0} = '{1}' in the phase of event {2} is not computed from the forces, so the controls cannot move it: "
    "the equations of generalized acceleration steering take the forces and sensed accelerations (AXB, AYB, "
    "AZB, ASM, LIFT, DRAG, ...), the propulsion and trim outputs, and the attitude angles (manual: not the "
    "integrals of the equations of motion; use feedback steering for those)"};

inline constexpr std::array all_steering_messages{
    steering_input_unused, steering_input_missing, steering_reads_late_variable, steering_event_not_later,
    steering_event_already_met, steering_not_square, steering_control_invalid, steering_equation_invalid,
};

}  // namespace openpost::sim::messages

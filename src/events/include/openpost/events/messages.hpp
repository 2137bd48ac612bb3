#pragma once
// The events domain's message catalog (STYLE.md P10). Identifiers are stable: tests and users
// rely on them. Each format's arguments are listed beside it; `all_messages` is for
// docs/messages.md. Values are in the deck's units.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::events::messages {

// {0} event number, {1} criterion, {2} target with unit, {3} phase (the event that began it),
// {4} time s, {5} evaluations, {6} |g| there with unit, {7} tolerance with unit
inline constexpr MessageSpec event_not_located{
    "EVENT_NOT_LOCATED", Severity::error,
    "event {0} ({1} = {2}) could not be located in the phase of event {3}: near t = {4} s, after {5} "
    "evaluations, {1} is still {6} from its value (tolerance {7})"};

// {0} event number, {1} criterion, {2} target with unit, {3} phase, {4} time s
inline constexpr MessageSpec event_criterion_not_finite{
    "EVENT_CRITERION_NOT_FINITE", Severity::error,
    "event {0} ({1} = {2}) could not be located in the phase of event {3}: {1} is not a finite number "
    "at t = {4} s"};

inline constexpr std::array all_messages{
    event_not_located,
    event_criterion_not_finite,
};

}  // namespace openpost::events::messages

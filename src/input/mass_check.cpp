// Deck checks of what an event does to the vehicle: its mass changes (manual Eqs. V-1, V-2, V-5)
// and its impulse (Eqs. VI-15, VI-16).

#include <fmt/format.h>

#include "deck_builder.hpp"
#include "openpost/input/deck_messages.hpp"

namespace openpost::input {

namespace msg = messages;

namespace {

void check_impulse(const Phase& p, Diagnostics& out) {
  constexpr InputId kDeltaV = input_id("DELV");
  constexpr InputId kPropellant = input_id("WPDELV");
  const InputSet& in = p.inputs;
  if (in.set_here(kDeltaV) && in.set_here(kPropellant))
    report(out, make_diagnostic(msg::kImpulseGivenTwice), in.find(kPropellant)->loc,
           fmt::format("{} / WPDELV", phase_label(p)), "DELV (a velocity) or WPDELV (a propellant weight), not both");
  const InputId given = in.set_here(kDeltaV) ? kDeltaV : kPropellant;
  if ((in.set_here(kDeltaV) || in.set_here(kPropellant)) && !in.set_here(input_id("ISPDV")))
    report(out, make_diagnostic(msg::kImpulseIspMissing, input_spec(given).name), in.find(given)->loc,
           fmt::format("{} / {}", phase_label(p), input_spec(given).name), "ISPDV = <specific impulse, s>");
}

}  // namespace

void check_mass_changes(const std::vector<Phase>& phases, Diagnostics& out) {
  constexpr InputId kJettison = input_id("WJETT");
  constexpr InputId kMassFraction = input_id("MFRACT");
  constexpr InputId kPropellantJettison = input_id("JETPRP");
  constexpr InputId kJettisonEvent = input_id("JETPEV");
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const Phase& p = phases[k];
    const InputSet& in = p.inputs;
    if (in.set_here(kJettison) && in.set_here(kMassFraction))
      report(out, make_diagnostic(msg::kJettisonTwice), in.find(kMassFraction)->loc,
             fmt::format("{} / MFRACT", phase_label(p)), "WJETT (a weight) or MFRACT (a mass-fraction table), not both");
    const bool at_event = in.text(kPropellantJettison).value_or("NONE") == "EVENT";
    if (at_event && !in.set_here(kJettisonEvent)) {
      report(out, make_diagnostic(msg::kJettisonEventMissing), in.find(kPropellantJettison)->loc,
             fmt::format("{} / JETPRP", phase_label(p)), "JETPEV = <an earlier event number>");
    } else if (in.set_here(kJettisonEvent)) {
      const double event = in.real(kJettisonEvent).value_or(0.0);
      bool earlier = false;
      for (std::size_t j = 0; j < k; ++j) earlier = earlier || phases[j].event_number == event;
      if (!earlier || !at_event)
        report(out, make_diagnostic(msg::kJettisonEventInvalid, fmt::format("{}", event), p.event_number),
               in.find(kJettisonEvent)->loc, fmt::format("{} / JETPEV", phase_label(p)),
               at_event ? "the number of an event before this one" : "JETPRP = 'EVENT' with it");
    }
    check_impulse(p, out);
  }
}

}  // namespace openpost::input

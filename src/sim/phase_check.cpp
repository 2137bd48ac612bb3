#include "openpost/sim/phase_check.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "openpost/sim/messages.hpp"
#include "openpost/sim/steering_messages.hpp"
#include "phase_setup.hpp"
#include "referenced_variables.hpp"

namespace openpost::sim {
namespace {

// The message without its phase ("event 3" read as "event"; "event 30" left alone in the phase
// of event 3): a table carried through every phase is one problem, reported at the first phase
// that has it.
std::string without_phase(std::string message, const input::Phase& phase) {
  const std::string event = "event " + messages::number_text(phase.event_number);
  const auto continues_number = [&](std::size_t end) {
    return end < message.size() && (std::isdigit(static_cast<unsigned char>(message[end])) || message[end] == '.');
  };
  for (std::size_t at = message.find(event); at != std::string::npos; at = message.find(event, at + 1))
    if (!continues_number(at + event.size())) message.replace(at, event.size(), "event");
  return message;
}

}  // namespace

Diagnostics check_phase_models(const input::Deck& deck) {
  constexpr std::array<std::string_view, 3> kModelChecks{messages::table_reads_forces.id,
                                                         messages::derivative_reads_auxiliary.id,
                                                         messages::steering_reads_late_variable.id};
  const std::vector<VariableId> referenced = referenced_variables(deck);
  Diagnostics found;
  std::vector<std::string> seen;
  for (const input::Phase& phase : deck.phases) {
    Diagnostics problems;
    try {
      (void)build_phase(deck, phase, 0.0, dynamics::RangeOrigin{}, referenced, problems);
    } catch (const DiagnosticError&) {
      continue;  // a problem of the flight's own (the run reports it where it occurs)
    }
    for (const Diagnostic& d : problems.items()) {
      if (std::ranges::find(kModelChecks, d.id) == kModelChecks.end()) continue;
      std::string key = d.id + ": " + without_phase(d.message, phase);
      if (std::ranges::find(seen, key) != seen.end()) continue;
      seen.push_back(std::move(key));
      found.add(d);
    }
  }
  return found;
}

}  // namespace openpost::sim

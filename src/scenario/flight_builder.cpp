// The deck's flight settings: every phase its events can start, and the transitions between them
// (openpost/scenario/flight_settings.hpp).
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <deque>
#include <set>
#include <string>
#include <utility>

#include "choices.hpp"
#include "event_builder.hpp"
#include "openpost/core/deck_variables.hpp"
#include "event_specs.hpp"
#include "initial_conditions.hpp"
#include "openpost/events/event_schedule.hpp"
#include "openpost/input/auxiliary_settings.hpp"
#include "openpost/input/schema.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/scenario/messages.hpp"
#include "openpost/sim/first_phase.hpp"
#include "openpost/sim/messages.hpp"
#include "phase_builder.hpp"
#include "referenced_variables.hpp"

namespace openpost::scenario {
namespace {

using input::input_id;
using sim::messages::number_text;

// The message without its phase ("event 3" read as "event"; "event 30" left alone in the phase
// of event 3): a problem carried through several phases is one problem, reported at the first.
std::string without_phase(std::string message, double event_number) {
  const std::string event = "event " + number_text(event_number);
  const auto continues_number = [&](std::size_t end) {
    return end < message.size() && (std::isdigit(static_cast<unsigned char>(message[end])) || message[end] == '.');
  };
  for (std::size_t at = message.find(event); at != std::string::npos; at = message.find(event, at + 1))
    if (!continues_number(at + event.size())) message.replace(at, event.size(), "event");
  return message;
}

// The problems of the phases, each once.
class ProblemSet {
 public:
  explicit ProblemSet(Diagnostics& out) : out_(out) {}
  // `fallback`: where a problem that has no place of its own is reported (a model's, such as a
  // table that cannot be built): the phase's $GENDAT.
  void add(Diagnostic d, double event_number, const SourceLoc& fallback) {
    if (!d.loc.line) d.loc = fallback;
    std::string key = fmt::format("{}|{}:{}:{}|{}", d.id, d.loc.file, d.loc.line, d.loc.column,
                                  without_phase(d.message, event_number));
    if (seen_.insert(std::move(key)).second) out_.add(std::move(d));
  }

 private:
  Diagnostics& out_;
  std::set<std::string> seen_;
};

// A phase that can be in force: the event that started it and the inputs then in force.
struct PhaseNode {
  std::size_t event = 0;
  input::InputSet inputs;
};

// Explores the phases the events can start, in every order the event logic allows, from the
// schedule itself: a state is the schedule (what has occurred, what is watched) with the phase in
// force; each event watched there may occur next.
class FlightBuilder {
 public:
  FlightBuilder(const input::Deck& deck, Diagnostics& out)
      : deck_(deck), out_(out), problems_(out), referenced_(referenced_variables(deck)) {}

  std::optional<sim::FlightSettings> build() {
    const std::size_t errors_before = out_.error_count();
    const input::Phase& first = deck_.phases.front();
    const input::InputSet& in = first.inputs;
    flight_.units = deck_.units;
    flight_.range_reference = input::range_reference_settings(deck_);
    flight_.launch_frame = {.latitude_kind = input::choice(in, input_id("LATLTP"), choices::kLaunchLatitudeKinds),
                            .latitude_rad = in.real(input_id("LATL")),
                            .longitude_rad = in.real(input_id("LONL")),
                            .azimuth_rad = in.real_or_default(input_id("AZL"))};
    flight_.final_event_number = in.real(input_id("FESN")).value_or(0.0);
    for (VariableId v : referenced_)
      if (peak_definition(v)) flight_.peaks.push_back(v);
    std::vector<events::EventSpec> specs = event_specs(deck_);
    for (std::size_t i = 0; i < specs.size(); ++i)
      flight_.events.push_back(sim::EventSettings{.spec = specs[i], .impulse = event_impulse(deck_.phases[i])});
    phase_for(0, first.inputs);
    if (phases_.front()) initial_state(*phases_.front());
    explore(events::EventSchedule(std::move(specs), flight_.final_event_number));
    if (out_.error_count() > errors_before) return std::nullopt;
    flight_.phases.reserve(phases_.size());
    for (std::optional<sim::PhaseSettings>& phase : phases_) flight_.phases.push_back(std::move(*phase));
    return std::move(flight_);
  }

 private:
  void initial_state(const sim::PhaseSettings& first) {
    try {
      flight_.initial_state = scenario::initial_state(deck_.phases.front().inputs, first);
    } catch (const DiagnosticError& e) {
      Diagnostic d = make_diagnostic(sim::messages::initial_state, e.diagnostic().message);
      d.loc = deck_.phases.front().loc;
      out_.add(std::move(d));
    }
  }

  // The index of the phase event `event` starts over the inputs `in_force`, built when new.
  std::size_t phase_for(std::size_t event, const input::InputSet& in_force) {
    for (std::size_t p = 0; p < nodes_.size(); ++p)
      if (nodes_[p].event == event && nodes_[p].inputs.same_as(in_force)) return p;
    const input::Phase& group = deck_.phases[event];
    const input::Phase phase{.event_number = group.event_number, .event_type = group.event_type, .inputs = in_force,
                             .own_inputs = group.own_inputs, .loc = group.loc};
    Diagnostics problems;
    std::optional<sim::PhaseSettings> settings;
    try {
      settings = build_phase(deck_, phase, referenced_, problems);
    } catch (const DiagnosticError& e) {
      problems.add(e.diagnostic());
    }
    for (const Diagnostic& d : problems.items()) problems_.add(d, group.event_number, group.loc);
    nodes_.push_back(PhaseNode{.event = event, .inputs = in_force});
    phases_.push_back(std::move(settings));
    return nodes_.size() - 1;
  }

  // The inputs in force once event `event` has occurred in phase `from` (the carry-over rule).
  [[nodiscard]] input::InputSet carried(std::size_t event, std::size_t from) const {
    input::InputSet next = deck_.phases[event].own_inputs;
    next.carry(nodes_[from].inputs);
    return next;
  }

  void transition(std::size_t from, std::size_t event) {
    if (flight_.transition(from, event)) return;
    const input::InputSet next = carried(event, from);
    const std::size_t to = phase_for(event, next);
    Diagnostics problems;
    sim::MassEvent mass = mass_event(deck_, deck_.phases[event], next, nodes_[from].inputs, problems);
    for (const Diagnostic& d : problems.items()) problems_.add(d, deck_.phases[event].event_number, deck_.phases[event].loc);
    flight_.set_transition(sim::PhaseTransition{.from = from, .event = event, .to = to, .mass = std::move(mass)});
  }

  // The schedule's state, a repeating event's occurrences counted to two: a third occurrence
  // meets the phases of the second again. Each event's state and count is one code, and runs of
  // equal codes are kept as (code, length): a chain of events, occurred up to one and waiting
  // after it, is a few numbers (one per event made the states of 10 000 events 800 MB).
  static std::vector<std::uint32_t> key_of(const events::EventSchedule& schedule, std::size_t phase) {
    std::vector<std::uint32_t> key{static_cast<std::uint32_t>(phase)};
    for (std::size_t i = 0; i < schedule.size(); ++i) {
      const auto code = static_cast<std::uint32_t>(static_cast<std::size_t>(schedule.state(i)) * 3 +
                                                   std::min<std::size_t>(schedule.occurrences(i), 2));
      if (key.size() > 1 && key[key.size() - 2] == code) {
        ++key.back();
      } else {
        key.push_back(code);
        key.push_back(1);
      }
    }
    return key;
  }

  void explore(events::EventSchedule start) {
    std::deque<std::pair<events::EventSchedule, std::size_t>> queue;
    std::set<std::vector<std::uint32_t>> seen{key_of(start, 0)};
    queue.emplace_back(std::move(start), 0);
    while (!queue.empty()) {
      auto [schedule, phase] = std::move(queue.front());
      queue.pop_front();
      for (const events::Monitored& m : schedule.monitored()) {
        transition(phase, m.index);
        events::EventSchedule after = schedule;
        after.occur(m.index);
        if (after.status() != events::ScheduleStatus::running) continue;
        const std::size_t next = flight_.transition(phase, m.index)->to;
        if (!seen.insert(key_of(after, next)).second) continue;
        if (seen.size() > kMaxEventStates) {
          Diagnostic d = make_diagnostic(messages::too_many_event_orders, kMaxEventStates);
          d.loc = deck_.phases.front().loc;
          out_.add(std::move(d));
          return;
        }
        queue.emplace_back(std::move(after), next);
      }
    }
  }

  const input::Deck& deck_;
  Diagnostics& out_;
  ProblemSet problems_;
  std::vector<VariableId> referenced_;
  std::vector<PhaseNode> nodes_;  // nodes_[p] is the phase phases_[p]
  std::vector<std::optional<sim::PhaseSettings>> phases_;  // empty where the phase has a deck error
  sim::FlightSettings flight_;
};

}  // namespace

std::optional<sim::FlightSettings> flight_settings(const input::Deck& deck, Diagnostics& out) {
  std::optional<sim::FlightSettings> settings = FlightBuilder(deck, out).build();
  if (!settings) return std::nullopt;
  // What stops event 1 whatever it meets (its mass); what its state meets (a table asked outside its
  // range, say) stops the flight, a run-time failure.
  if (std::optional<Diagnostic> problem = sim::check_start(*settings)) {
    problem->loc = deck.phases.front().loc;
    out.add(std::move(*problem));
    return std::nullopt;
  }
  return settings;
}

}  // namespace openpost::scenario

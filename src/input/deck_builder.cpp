#include "deck_builder.hpp"

#include <fmt/format.h>

#include "openpost/core/deck_variables.hpp"
#include "openpost/input/deck_messages.hpp"
#include "choices.hpp"
#include "openpost/input/environment_settings.hpp"

namespace openpost::input {

namespace msg = messages;

namespace {

constexpr InputId kEvent = input_id("EVENT");
constexpr InputId kEventType = input_id("EVTYPE");
constexpr InputId kCriterion = input_id("CRITR");
constexpr InputId kValue = input_id("VALUE");
constexpr InputId kRepeatIncrement = input_id("REPINC");
constexpr InputId kRepeatCount = input_id("REPNUM");
constexpr InputId kRepeatValues = input_id("REPVAL");
constexpr InputId kFinalEvent = input_id("FESN");

EventType event_type_of(const InputSet& values) { return choice(values, kEventType, choices::kEventTypes); }

const SourceLoc& loc_of(const BoundGroup& g, InputId id) {
  const InputValue* v = g.values.find(id);
  return v ? v->loc : g.loc;
}

std::string key_of(const BoundGroup& g, InputId id) { return fmt::format("{} / {}", g.label, input_spec(id).name); }

}  // namespace

void report(Diagnostics& out, Diagnostic d, const SourceLoc& loc, std::string key, std::string expected,
            std::string suggestion) {
  d.loc = loc;
  d.key_path = std::move(key);
  d.expected = std::move(expected);
  d.suggestion = std::move(suggestion);
  out.add(std::move(d));
}

const Phase* phase_at(const std::vector<Phase>& phases, double number) {
  for (const Phase& p : phases)
    if (p.event_number == number) return &p;
  return nullptr;
}

std::string expected_event_numbers(std::span<const Phase> phases) {
  std::string numbers;
  for (const Phase& p : phases) numbers += fmt::format("{}{}", numbers.empty() ? "" : ", ", p.event_number);
  return fmt::format("one of the event numbers: {}", numbers);
}

void check_events(const std::vector<const BoundGroup*>& gendat, Diagnostics& out) {
  std::optional<double> previous;
  for (std::size_t k = 0; k < gendat.size(); ++k) {
    const BoundGroup& g = *gendat[k];
    const std::optional<double> number = g.values.real(kEvent);
    const std::string shown = number ? fmt::format("{}", *number) : "?";
    if (k == 0) {
      for (InputId id : {kCriterion, kValue, kRepeatIncrement, kRepeatCount, kRepeatValues})
        if (g.was_assigned(id))
          report(out, make_diagnostic(msg::kFirstEventCriterion, input_spec(id).name), loc_of(g, id), key_of(g, id),
                 "initial conditions and first-phase inputs");
    } else {
      if (!number && !g.was_assigned(kEvent))
        report(out, make_diagnostic(msg::kEventMissing), g.loc, g.label, "EVENT = <number> in every $GENDAT after the first");
      if (!g.values.has(kCriterion) && !g.was_assigned(kCriterion))
        report(out, make_diagnostic(msg::kCriterionMissing, shown), g.loc, g.label,
               "CRITR = '<variable>' and VALUE = <value>, e.g. CRITR = 'TIME', VALUE = 30.0");
      const bool repeating = event_type_of(g.values) == EventType::repeating;
      const bool has_list = g.was_assigned(kRepeatValues);
      if (repeating) {
        const bool has_increment = g.was_assigned(kRepeatIncrement) && g.was_assigned(kRepeatCount);
        if (has_list == has_increment)
          report(out, make_diagnostic(msg::kRepeatIncomplete, shown, has_list ? "REPVAL or REPINC/REPNUM, not both"
                                                                               : "REPINC and REPNUM, or REPVAL"),
                 loc_of(g, kEventType), key_of(g, kEventType), "REPINC and REPNUM (with VALUE the first), or REPVAL");
      } else {
        for (InputId id : {kRepeatIncrement, kRepeatCount, kRepeatValues})
          if (g.was_assigned(id))
            report(out, make_diagnostic(msg::kRepeatOnlyForRepeating, input_spec(id).name, shown), loc_of(g, id),
                   key_of(g, id), "EVTYPE = 'REPEATING'");
      }
      if (g.values.has(kCriterion) && !g.was_assigned(kValue) && !(repeating && has_list))
        report(out, make_diagnostic(msg::kValueMissing, shown), loc_of(g, kCriterion), key_of(g, kCriterion),
               "VALUE = <the criterion's value at the event>");
      // TIME starts at 0 and TDURP at each phase's start, and both only grow: a negative value is
      // never reached (the flight ran to its step cap; issue 24).
      const std::optional<VariableId> criterion = g.values.variable(kCriterion);
      if (const std::optional<double> value = g.values.real(kValue);
          criterion && value && *value < 0.0 && (*criterion == variable_id("TIME") || *criterion == variable_id("TDURP")))
        report(out, make_diagnostic(msg::kTimeNeverReached, shown, variable_info(*criterion).name, *value),
               loc_of(g, kValue), key_of(g, kValue), fmt::format("VALUE >= 0 s of {}", variable_info(*criterion).name));
    }
    const double n = number.value_or(k == 0 ? 1.0 : previous.value_or(0.0));
    if (previous && number && !(*number > *previous))
      report(out, make_diagnostic(msg::kEventNotIncreasing, *number, *previous), loc_of(g, kEvent), key_of(g, kEvent),
             fmt::format("an event number greater than {}", *previous));
    if (number || k == 0) previous = n;
  }
}

std::string phase_label(const Phase& p) { return fmt::format("$GENDAT (event {})", p.event_number); }

bool sets_input_in(const Phase& p, std::initializer_list<std::string_view> categories) {
  for (std::size_t i = 0; i < all_inputs().size(); ++i)
    if (p.inputs.set_here(static_cast<InputId>(i)))
      for (std::string_view category : categories)
        if (all_inputs()[i].category == category) return true;
  return false;
}

std::optional<Deck> build_deck(BoundDeck bound, UnitSystem units, const std::string& path, Diagnostics& out) {
  const std::vector<BoundGroup>& groups = bound.groups;
  std::vector<const BoundGroup*> gendat, tables;
  const BoundGroup* search = nullptr;
  const BoundGroup* monte = nullptr;
  for (const BoundGroup& g : groups) {
    if (g.kind == GroupKind::monte) {
      if (monte)
        report(out, make_diagnostic(msg::kMonteRepeated), g.loc, g.label, "one $MONTE group");
      else
        monte = &g;
    }
    if (g.kind == GroupKind::gendat) gendat.push_back(&g);
    if (g.kind == GroupKind::table) tables.push_back(&g);
    if (g.kind == GroupKind::search) {
      if (search)
        report(out, make_diagnostic(msg::kSearchRepeated), g.loc, g.label, "one $SEARCH group");
      else
        search = &g;
    }
  }
  if (gendat.empty()) {
    report(out, make_diagnostic(msg::kDeckEmpty), SourceLoc{path, 1, 1}, "",
           "a $GENDAT group with the initial conditions (event 1)");
    return std::nullopt;
  }

  check_events(gendat, out);
  check_initial_conditions(*gendat.front(), out);
  check_target_state(*gendat.front(), out);

  Deck deck;
  deck.path = path;
  deck.units = units;
  for (std::size_t k = 0; k < gendat.size(); ++k) {
    Phase phase;
    phase.event_number = gendat[k]->values.real(kEvent).value_or(k == 0 ? 1.0 : 0.0);
    phase.event_type = event_type_of(gendat[k]->values);
    phase.inputs = gendat[k]->values;
    phase.own_inputs = gendat[k]->values;
    if (k > 0) phase.inputs.carry(deck.phases.back().inputs);
    phase.loc = gendat[k]->loc;
    deck.phases.push_back(std::move(phase));
  }

  const BoundGroup& first = *gendat.front();
  if (const std::optional<double> fesn = first.values.real(kFinalEvent)) {
    const Phase* final_phase = deck.find_phase(*fesn);
    if (!final_phase)
      report(out, make_diagnostic(msg::kFesnNoSuchEvent, *fesn), loc_of(first, kFinalEvent), key_of(first, kFinalEvent),
             expected_event_numbers(deck.phases));
    else if (final_phase == &deck.phases.front())
      report(out, make_diagnostic(msg::kFesnFirstEvent, *fesn), loc_of(first, kFinalEvent), key_of(first, kFinalEvent),
             deck.phases.size() > 1 ? expected_event_numbers(std::span(deck.phases).subspan(1))
                                    : "a later $GENDAT (EVENT, CRITR, VALUE) whose event FESN names");
  } else if (!first.was_assigned(kFinalEvent)) {
    report(out, make_diagnostic(msg::kFesnMissing), first.loc, first.label,
           "FESN = <the number of the event that ends the problem> in the first $GENDAT");
  }

  deck.user_variables = std::move(bound.user_variables);
  for (const PeakUse& use : bound.peak_uses) {
    const double event = *peak_definition(use.variable)->since_event;
    if (!deck.find_phase(event))
      report(out, make_diagnostic(msg::kPeakEventUnknown, variable_info(use.variable).name, event), use.loc, use.key,
             expected_event_numbers(deck.phases));
  }
  deck.tables = build_tables(tables, deck.phases, units, out);
  check_aerodynamics(deck.phases, out);
  check_mass_changes(deck.phases, out);
  check_heating(deck, out);
  check_propulsion(deck, out);
  check_auxiliary(deck, out);
  // The environment of the first phase, and of every later phase whose group changes it.
  for (const Phase& phase : deck.phases) {
    const bool changes = &phase == &deck.phases.front() || sets_input_in(phase, {"planet", "atmosphere"});
    if (changes && !out.has_errors() && environment_settings(deck, phase, out)) check_environment(deck, phase, out);
  }
  if (search) {
    check_search(*search, deck.phases, deck.tables, deck.units, out);
    deck.search = search->values;
    deck.search_loc = search->loc;
  }
  if (monte) {
    check_monte(*monte, deck.phases, deck.units, search != nullptr, out);
    deck.monte = monte->values;
  }
  if (out.has_errors()) return std::nullopt;
  return deck;
}

}  // namespace openpost::input

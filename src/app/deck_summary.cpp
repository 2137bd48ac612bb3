#include "deck_summary.hpp"

#include <fmt/format.h>

#include "openpost/input/monte_definition.hpp"

namespace openpost::app {

namespace {

using input::input_id;

std::string text_or(const input::InputSet& in, input::InputId id, std::string_view fallback) {
  return in.text(id).value_or(std::string(fallback));
}

std::string in_deck_units(double si, Dimension d, UnitSystem units) {
  const std::string_view unit = deck_unit(d, units).symbol;
  return unit.empty() ? fmt::format("{:g}", from_si(si, d, units)) : fmt::format("{:g} {}", from_si(si, d, units), unit);
}

std::string event_line(const input::Phase& phase, bool first, UnitSystem units) {
  if (first) return "start of the trajectory";
  const auto criterion = phase.inputs.variable(input_id("CRITR"));
  if (!criterion) return "no criterion";
  const VariableInfo& v = variable_info(*criterion);
  const auto value = phase.inputs.real(input_id("VALUE"));
  std::string type;
  switch (phase.event_type) {
    case input::EventType::primary: break;
    case input::EventType::secondary: type = " (secondary)"; break;
    case input::EventType::roving: type = " (roving)"; break;
    case input::EventType::repeating: type = " (repeating)"; break;
  }
  return fmt::format("when {} = {}{}", v.name, value ? in_deck_units(*value, v.dimension, units) : "(list)", type);
}

}  // namespace

std::string summarize(const input::Deck& deck) {
  std::string monte;
  if (deck.monte) {
    const input::MonteDefinition m = input::monte_definition(deck);
    monte = fmt::format(", Monte Carlo: {} sample(s) of {} dispersed input(s){}", m.sample_count(), m.dispersions.size(),
                        m.retarget ? ", each re-targeted" : "");
  }
  std::string out = fmt::format("{}: valid. Units {}; {} event(s), {} table(s), {}{}.\n", deck.path,
                                deck.units == UnitSystem::english ? "ENGLISH" : "METRIC", deck.phases.size(),
                                deck.tables.size(), deck.search ? "a $SEARCH problem" : "no search", monte);
  const double final_event = *deck.phases.front().inputs.real(input_id("FESN"));
  for (std::size_t k = 0; k < deck.phases.size(); ++k) {
    const input::Phase& p = deck.phases[k];
    const input::InputSet& in = p.inputs;
    out += fmt::format("  event {:<8g} {}{}\n", p.event_number, event_line(p, k == 0, deck.units),
                       p.event_number == final_event ? "  (final event)" : "");
    if (p.event_number == final_event) break;
    out += fmt::format("    phase: planet {}, gravity {}, atmosphere {}, aerodynamics {}, {} with DT = {}\n",
                       text_or(in, input_id("PLANET"), "?"), text_or(in, input_id("GRAV"), "?"),
                       text_or(in, input_id("ATMOS"), "?"), text_or(in, input_id("AERO"), "?"),
                       text_or(in, input_id("INTEG"), "?"),
                       in_deck_units(in.real(input_id("DT")).value_or(0.0), Dimension::time, deck.units));
  }
  for (const input::DeckTable& t : deck.tables) {
    std::string args;
    for (const std::string& a : t.spec.argument_names) args += fmt::format("{}{}", args.empty() ? "" : ", ", a);
    out += fmt::format("  table {} of {}: {} value(s)\n", t.spec.name, args, t.spec.values.size());
  }
  return out;
}

std::string format_variable_list(const std::vector<const VariableInfo*>& variables) {
  std::string out = fmt::format("{:<8} {:<22} {:<10} {}\n", "NAME", "UNIT (METRIC|ENGLISH)", "CATEGORY", "MEANING");
  for (const VariableInfo* v : variables) {
    const std::string_view m = deck_unit(v->dimension, UnitSystem::metric).symbol;
    const std::string_view e = deck_unit(v->dimension, UnitSystem::english).symbol;
    const std::string unit = m.empty() ? "-" : m == e ? std::string(m) : fmt::format("{} | {}", m, e);
    out += fmt::format("{:<8} {:<22} {:<10} {}\n", v->name, unit, v->category, v->meaning);
  }
  return out;
}

}  // namespace openpost::app

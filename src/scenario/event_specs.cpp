#include "event_specs.hpp"

#include "openpost/events/criterion_tolerance.hpp"
#include "choices.hpp"
#include "openpost/input/schema.hpp"

namespace openpost::scenario {
namespace {

using input::input_id;

events::EventKind kind_of(input::EventType type) {
  switch (type) {
    case input::EventType::primary: return events::EventKind::primary;
    case input::EventType::secondary: return events::EventKind::secondary;
    case input::EventType::roving: return events::EventKind::roving;
    case input::EventType::repeating: return events::EventKind::repeating;
  }
  return events::EventKind::primary;
}

std::vector<double> values_of(const input::InputSet& in, input::EventType type) {
  if (type == input::EventType::repeating) {
    if (const input::InputValue* list = in.find(input_id("REPVAL"))) {
      std::vector<double> values;
      for (std::size_t e = 1; e <= list->elements.size(); ++e)
        if (const std::optional<double> v = in.real(input_id("REPVAL"), e)) values.push_back(*v);
      return values;
    }
    return events::repeating_values(in.real(input_id("VALUE")).value_or(0.0),
                                    in.real(input_id("REPINC")).value_or(0.0),
                                    static_cast<std::size_t>(in.integer(input_id("REPNUM")).value_or(1)));
  }
  if (const std::optional<double> value = in.real(input_id("VALUE"))) return {*value};
  return {};
}

}  // namespace

std::vector<events::EventSpec> event_specs(const input::Deck& deck) {
  std::vector<events::EventSpec> specs;
  for (const input::Phase& phase : deck.phases) {
    const input::InputSet& in = phase.own_inputs;
    events::EventSpec spec;
    spec.number = phase.event_number;
    spec.kind = kind_of(phase.event_type);
    spec.loc = phase.loc;
    if (const std::optional<VariableId> criterion = in.variable(input_id("CRITR"))) {
      spec.criterion = *criterion;
      spec.values = values_of(in, phase.event_type);
      spec.tolerance = in.real(input_id("CRTOL")).value_or(events::default_criterion_tolerance(*criterion));
      spec.direction = input::choice(in, input_id("CRDIR"), choices::kCrossingDirections);
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace openpost::scenario

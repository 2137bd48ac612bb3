#include "openpost/montecarlo/sample_flight.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>

#include "openpost/input/search_definition.hpp"
#include "openpost/optimize/search.hpp"
#include "openpost/optimize/trajectory_model.hpp"
#include "openpost/scenario/flight_settings.hpp"
#include "openpost/sim/flight.hpp"
#include "openpost/sim/messages.hpp"

namespace openpost::montecarlo {

namespace {

constexpr std::array<std::string_view, 4> kStatusNames = {"done", "not_converged", "aborted", "failed"};

// MCVR(j) at MCEV(j) (the plus side of the event, as a search reads it) or where the flight ended.
std::vector<double> outputs_of(const sim::FlightResult& result, const input::MonteDefinition& definition) {
  std::vector<double> values;
  for (const input::MonteOutput& o : definition.outputs) {
    if (!o.event) {
      values.push_back(result.final_values[o.variable]);
      continue;
    }
    const auto it = std::ranges::find_if(result.events, [&](const sim::EventOccurrence& e) { return e.number == *o.event; });
    values.push_back(it != result.events.end() ? it->values[o.variable] : std::numeric_limits<double>::quiet_NaN());
  }
  return values;
}

// The deck's $SEARCH on the sample's deck: the deck of its final point, whether it converged, and why not.
struct Retargeted {
  input::Deck deck;
  bool converged = false;
  std::string reason;
  bool interrupted = false;
};

Retargeted retarget(const input::Deck& deck, const std::stop_token& stop) {
  const input::SearchDefinition search = input::search_definition(deck);
  sim::FlightOptions flights;
  flights.stop = stop;
  const optimize::TrajectoryModel model(deck, search, optimize::PerturbedFlights::resumed, flights);
  optimize::SearchSettings settings = optimize::search_settings(search);
  settings.threads = 1;  // the samples run in parallel
  settings.stop = stop;
  const optimize::SearchResult result =
      optimize::solve(*optimize::search_method(search.method), model, optimize::problem_spec(search), settings);
  return {.deck = model.deck_at(result.u), .converged = result.converged, .reason = result.reason,
          .interrupted = result.interrupted};
}

}  // namespace

std::string_view status_name(SampleStatus status) { return kStatusNames[static_cast<std::size_t>(status)]; }

std::optional<SampleStatus> find_status(std::string_view name) {
  for (std::size_t k = 0; k < kStatusNames.size(); ++k)
    if (kStatusNames[k] == name) return static_cast<SampleStatus>(k);
  return std::nullopt;
}

SampleOutcome fly_sample(const input::Deck& nominal, const input::MonteDefinition& definition,
                         const SampleInputs& inputs, const std::stop_token& stop) {
  SampleOutcome outcome;
  outcome.outputs_si.assign(definition.outputs.size(), std::numeric_limits<double>::quiet_NaN());
  if (inputs.failure) {
    outcome.reason = *inputs.failure;
    return outcome;
  }
  input::Deck deck = nominal;
  for (std::size_t i = 0; i < definition.dispersions.size(); ++i) {
    const input::Dispersion& d = definition.dispersions[i];
    input::set_input(deck, d.phase, d.input, d.element, inputs.values_si[i]);
  }
  std::optional<Retargeted> search;
  if (definition.retarget) {
    search = retarget(deck, stop);
    if (search->interrupted) {
      outcome.interrupted = true;
      return outcome;
    }
    deck = std::move(search->deck);
  }
  Diagnostics problems;
  const std::optional<sim::FlightSettings> settings = scenario::flight_settings(deck, problems);
  if (!settings) {
    outcome.reason = fmt::format("the sample's deck is not valid: {}", sim::messages::first_error_text(problems));
    return outcome;
  }
  sim::FlightOptions options;
  options.stop = stop;
  const sim::FlightResult result = sim::fly(*settings, nullptr, options);
  if (result.end == sim::FlightEnd::interrupted) {
    outcome.interrupted = true;
    return outcome;
  }
  outcome.outputs_si = outputs_of(result, definition);
  outcome.reason = result.reason;
  switch (result.end) {
    case sim::FlightEnd::final_event: outcome.status = SampleStatus::done; break;
    case sim::FlightEnd::aborted: outcome.status = SampleStatus::aborted; break;
    default: outcome.status = SampleStatus::failed; break;
  }
  if (search && !search->converged && outcome.status == SampleStatus::done) {
    outcome.status = SampleStatus::not_converged;
    outcome.reason = fmt::format("the search did not converge: {}", search->reason);
  }
  return outcome;
}

}  // namespace openpost::montecarlo

#include "openpost/montecarlo/runner.hpp"

#include <omp.h>

#include "openpost/core/thread_team.hpp"

#include <cstdint>
#include <exception>
#include <limits>
#include <vector>

#include "openpost/montecarlo/sample_flight.hpp"
#include "openpost/montecarlo/sampler.hpp"

namespace openpost::montecarlo {

output::SampleRow sample_row(std::size_t sample, const input::MonteDefinition& definition,
                             const std::vector<double>& inputs_si, const SampleOutcome& outcome, UnitSystem units) {
  output::SampleRow row;
  row.sample = sample;
  row.status = std::string(status_name(outcome.status));
  row.reason = outcome.reason;
  for (std::size_t i = 0; i < definition.dispersions.size(); ++i)
    row.inputs.push_back(i < inputs_si.size() ? from_si(inputs_si[i], definition.dispersions[i].dimension, units)
                                              : std::numeric_limits<double>::quiet_NaN());
  for (std::size_t j = 0; j < definition.outputs.size(); ++j)
    row.outputs.push_back(from_si(outcome.outputs_si[j], variable_info(definition.outputs[j].variable).dimension, units));
  return row;
}

bool run_samples(const input::Deck& nominal, const input::MonteDefinition& definition, const RunOptions& options) {
  const Sampler sampler(definition);
  std::vector<std::size_t> samples;
  for (std::size_t i = options.rank; i < definition.sample_count(); i += options.ranks)
    if (!options.already_done || !options.already_done(i)) samples.push_back(i);
  const auto count = static_cast<std::int64_t>(samples.size());
  const int team = thread_team(options.threads, samples.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::int64_t k = 0; k < count; ++k) {
    if (options.stop.stop_requested()) continue;
    const std::size_t sample = samples[static_cast<std::size_t>(k)];
    const SampleInputs inputs = sampler.draw(sample);
    SampleOutcome outcome;
    try {
      outcome = fly_sample(nominal, definition, inputs, options.stop);
    } catch (const std::exception& e) {  // none may leave the parallel region
      outcome.status = SampleStatus::failed;
      outcome.reason = e.what();
      outcome.outputs_si.assign(definition.outputs.size(), std::numeric_limits<double>::quiet_NaN());
    }
    if (outcome.interrupted) continue;
    output::SampleRow row = sample_row(sample, definition, inputs.values_si, outcome, nominal.units);
#pragma omp critical(openpost_montecarlo_rows)
    options.on_sample(std::move(row));
  }
  return !options.stop.stop_requested();
}

}  // namespace openpost::montecarlo

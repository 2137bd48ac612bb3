#pragma once
// One sample of a Monte Carlo run (docs/montecarlo.md): the nominal deck with the sample's
// dispersed inputs set at their events (input::set_input, as a search's independent variables
// are), its flight settings formed as `check` forms them, the trajectory flown (with RETARG, the
// deck's $SEARCH run first from the nominal's first guess, and its final point flown), and the
// outputs read at their events.

#include <cstddef>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "openpost/input/deck.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/montecarlo/sampler.hpp"

namespace openpost::montecarlo {

enum class SampleStatus {
  done,           // the final event occurred (RETARG: and the search converged)
  not_converged,  // RETARG: the search did not converge; its final point was flown
  aborted,        // a pseudo-abort (MAXTIM, ALTMAX, ALTMIN)
  failed,         // a numerical failure, a deck error of the sample's values, an event not reached
};

// "done", "not_converged", "aborted", "failed": samples.csv's STATUS.
[[nodiscard]] std::string_view status_name(SampleStatus status);
[[nodiscard]] std::optional<SampleStatus> find_status(std::string_view name);

struct SampleOutcome {
  SampleStatus status = SampleStatus::failed;
  std::string reason;                // why the trajectory ended, or why it failed
  std::vector<double> outputs_si;    // MCVR(j) at MCEV(j); NaN where it was not reached
  bool interrupted = false;          // the stop came while it flew: not a result, flown again on --resume
};

[[nodiscard]] SampleOutcome fly_sample(const input::Deck& nominal, const input::MonteDefinition& definition,
                                       const SampleInputs& inputs, const std::stop_token& stop);

}  // namespace openpost::montecarlo

#include "openpost/atmosphere/atmosphere.hpp"

#include <fmt/format.h>

#include <string>
#include <utility>

#include "openpost/atmosphere/messages.hpp"
#include "openpost/core/diagnostic.hpp"

namespace openpost::atmosphere {

void Atmosphere::throw_out_of_range(double altitude_m) const {
  Diagnostic d = make_diagnostic(messages::altitude_out_of_range, name_, altitude_m, range_.floor_m, range_.ceiling_m);
  d.key_path = fmt::format("ATMOS = '{}' / ATMOUT", name_);
  d.expected = fmt::format("ALTITO in [{}, {}] m", range_.floor_m, range_.ceiling_m);
  d.suggestion = "choose ATMOUT = 'CLAMP' to hold the values at the range's limit";
  throw DiagnosticError(std::move(d));
}

}  // namespace openpost::atmosphere

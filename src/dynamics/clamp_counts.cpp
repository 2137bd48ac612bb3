#include "openpost/dynamics/clamp_counts.hpp"

#include <variant>

#include "openpost/vehicle/clamp_counts.hpp"

namespace openpost::dynamics {

void add_clamp_counts(const FlightModel& model, math::TableClampCounts& counts) {
  if (model.atmosphere) model.atmosphere->add_clamp_counts(counts);
  model.wind.add_clamp_counts(counts);
  vehicle::add_clamp_counts(model.aerodynamics, counts);
  vehicle::add_clamp_counts(model.propulsion, counts);
  vehicle::add_clamp_counts(model.heating, counts);
  vehicle::add_clamp_counts(model.trim, counts);
  if (const auto* angular = std::get_if<guidance::AngularSteering>(&model.steering))
    for (const guidance::ChannelLaw& law : angular->channels) guidance::add_clamp_counts(law, counts);
}

}  // namespace openpost::dynamics

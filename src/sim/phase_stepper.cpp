#include "phase_stepper.hpp"

namespace openpost::sim {

void emplace_stepper(std::optional<Stepper>& stepper, const PhaseSettings& setup, std::size_t dimension) {
  const double mu = setup.model.planet.mu_m3_s2;
  switch (setup.integrator) {
    case IntegratorKind::rk4: stepper.emplace(std::in_place_type<integrators::Rk4>, dimension); return;
    case IntegratorKind::rk8: stepper.emplace(std::in_place_type<integrators::Shanks8>, dimension); return;
    case IntegratorKind::adams:
      stepper.emplace(std::in_place_type<integrators::Adams>, dimension, setup.adams_tolerances);
      return;
    case IntegratorKind::laplace: stepper.emplace(std::in_place_type<integrators::Laplace>, dimension, mu); return;
    case IntegratorKind::encke_rk4:
      stepper.emplace(std::in_place_type<integrators::Encke<integrators::Rk4Method>>, dimension, mu);
      return;
    case IntegratorKind::encke_rk8:
      stepper.emplace(std::in_place_type<integrators::Encke<integrators::Shanks8Method>>, dimension, mu);
      return;
  }
}

}  // namespace openpost::sim

#include "openpost/events/criterion_tolerance.hpp"

namespace openpost::events {

double default_criterion_tolerance(Dimension dimension) {
  // Beside each: a large magnitude in a trajectory (the tolerance is at least 10 of its ulps)
  // and the usual rates of change (tolerance / rate is the event-time error; docs/events.md,
  // section 4).
  switch (dimension) {
    case Dimension::dimensionless: return 1e-10;              // Mach 40; 0.01-1 /s
    case Dimension::length: return 1e-6;                      // 4.2e7 m; 10-1e4 m/s
    case Dimension::area: return 1e-8;                        // 100 m^2
    case Dimension::mass: return 1e-6;                        // 3e6 kg; 10-1e4 kg/s
    case Dimension::time: return 1e-9;                        // 1e5 s; 1
    case Dimension::force: return 1e-5;                       // 3.5e7 N; 1e2-1e5 N/s
    case Dimension::pressure: return 1e-6;                    // 1e5 Pa; 10-1e4 Pa/s
    case Dimension::density: return 1e-12;                    // 1.3 kg/m^3; 1e-6-0.05 kg/m^3/s
    case Dimension::temperature: return 1e-8;                 // 2000 K; 0.01-1 K/s
    case Dimension::speed: return 1e-8;                       // 1.2e4 m/s; 1-100 m/s^2
    case Dimension::acceleration: return 1e-8;                // 100 m/s^2; 0.1-10 m/s^3
    case Dimension::angle: return 1e-10;                      // 2 pi rad; 1e-4-0.1 rad/s
    case Dimension::angular_rate: return 1e-12;               // 1 rad/s; 1e-3-0.1 rad/s^2
    case Dimension::mass_flow_rate: return 1e-8;              // 1e4 kg/s; 1-100 kg/s^2
    case Dimension::heat_flux: return 1e-6;                   // 1e7 W/m^2; 1e3-1e5 W/m^2/s
    case Dimension::heat_load: return 1e-3;                   // 1e9 J/m^2; 1e3-1e6 W/m^2
    case Dimension::gravitational_parameter: return 1e3;      // 4e14 m^3/s^2 (a constant)
    case Dimension::specific_energy: return 1e-4;             // 6.3e7 m^2/s^2; 1e2-1e5 m^2/s^3
    case Dimension::moment_of_inertia: return 1e-6;           // 1e7 kg m^2
    case Dimension::torque: return 1e-6;                      // 1e6 N m
    case Dimension::specific_angular_momentum: return 1e-3;   // 1.5e11 m^2/s; 1e2-1e5 m^2/s^2
    case Dimension::force_rate: return 1e-6;                  // 1e5 N/s
  }
  return 1e-10;
}

double default_criterion_tolerance(VariableId criterion) {
  return default_criterion_tolerance(variable_info(criterion).dimension);
}

}  // namespace openpost::events

#pragma once
// The "aeroheating" stage of the equations of motion (docs/heating.md): the heat rates and the
// heating indicators (Eqs. V-23 to V-37) from the air data computed before it, and the heat loads,
// their time integrals, which the state carries across every event. It does not touch the
// trajectory: it writes only heating variables and the heating block of dxdt.

#include <span>

#include "openpost/core/variable_values.hpp"
#include "openpost/vehicle/heating.hpp"

namespace openpost::dynamics {

// Writes HEATRT HTURB HRQV HKGT, the loads TLHEAT HIQV HIALP HILAM HITURB (from x), the panel heats
// HPANL1..10 and WPANL, and the rates of the loads into dxdt. Reads DENS VELA MACH DYNP ALPHA ALPTOT
// ALTITO and the tables' arguments from `values`.
void evaluate_heating(const vehicle::HeatingModel& model, std::span<const double> x, std::span<double> dxdt,
                      VariableValues& values);

}  // namespace openpost::dynamics

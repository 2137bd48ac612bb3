#pragma once
// The atmospheres defined by a few inputs: vacuum (ATMOS = 'NONE'), exponential
// (ATMOS = 'EXPONENTIAL') and table lookup (ATMOS = 'TABLE', Eq. IV-5).

#include <optional>

#include "openpost/atmosphere/atmosphere.hpp"
#include "openpost/atmosphere/settings.hpp"
#include "openpost/math/table.hpp"

namespace openpost::atmosphere {

// No air: zero pressure, density, temperature, speed of sound and viscosity (mach_number
// returns 0 for a zero speed of sound).
class VacuumAtmosphere final : public Atmosphere {
 public:
  [[nodiscard]] AtmosphereState evaluate(double /*altitude_m*/) const override { return {}; }
};

// rho = rho0 exp(-(h - h0)/H), p = rho R* T / M at the isothermal temperature T, speed of sound
// given or (gamma R* T / M)^(1/2). Settings must have passed validate_atmosphere.
class ExponentialAtmosphere final : public Atmosphere {
 public:
  explicit ExponentialAtmosphere(const ExponentialSettings& settings);

  [[nodiscard]] AtmosphereState evaluate(double altitude_m) const override;

 private:
  ExponentialSettings settings_;
  double temperature_K_;
  double speed_of_sound_m_s_;
  double viscosity_Pa_s_;
};

// Eq. IV-5: pressure and temperature tables versus altitude; density rho = P M / (R* T) and speed
// of sound (gamma R* T / M)^(1/2) where their tables are omitted. Each table's own INTERP and
// OUTSIDE apply. Built by make_atmosphere, which validates the tables.
class TableAtmosphere final : public Atmosphere {
 public:
  TableAtmosphere(const TableAtmosphereSettings& settings, math::Table1D pressure, math::Table1D temperature,
                  std::optional<math::Table1D> density, std::optional<math::Table1D> speed_of_sound);

  [[nodiscard]] AtmosphereState evaluate(double altitude_m) const override;
  // Its tables' clamped look-ups (each table's own OUTSIDE), by NAME.
  void add_clamp_counts(math::TableClampCounts& counts) const override;

 private:
  double gamma_;
  double molecular_weight_kg_kmol_;
  SutherlandConstants sutherland_;
  math::Table1D pressure_;
  math::Table1D temperature_;
  std::optional<math::Table1D> density_;
  std::optional<math::Table1D> speed_of_sound_;
};

}  // namespace openpost::atmosphere

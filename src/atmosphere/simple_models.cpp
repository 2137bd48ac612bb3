#include "openpost/atmosphere/simple_models.hpp"

#include <cmath>
#include <utility>

namespace openpost::atmosphere {

ExponentialAtmosphere::ExponentialAtmosphere(const ExponentialSettings& settings)
    : settings_(settings),
      temperature_K_(settings.temperature_K.value_or(kStandardGravity_m_s2 * settings.scale_height_m *
                                                     settings.molecular_weight_kg_kmol / kGasConstant_J_kmol_K)),
      speed_of_sound_m_s_(settings.speed_of_sound_m_s.value_or(
          speed_of_sound_m_s(temperature_K_, settings.molecular_weight_kg_kmol, settings.gamma))),
      viscosity_Pa_s_(sutherland_viscosity_Pa_s(temperature_K_, settings.sutherland)) {}

AtmosphereState ExponentialAtmosphere::evaluate(double altitude_m) const {
  const double density = settings_.reference_density_kg_m3 *
                         std::exp(-(altitude_m - settings_.reference_altitude_m) / settings_.scale_height_m);
  const double pressure = density * kGasConstant_J_kmol_K * temperature_K_ / settings_.molecular_weight_kg_kmol;
  return {pressure, density, temperature_K_, speed_of_sound_m_s_, viscosity_Pa_s_};
}

TableAtmosphere::TableAtmosphere(const TableAtmosphereSettings& settings, math::Table1D pressure,
                                 math::Table1D temperature, std::optional<math::Table1D> density,
                                 std::optional<math::Table1D> speed_of_sound)
    : gamma_(settings.gamma),
      molecular_weight_kg_kmol_(settings.molecular_weight_kg_kmol),
      sutherland_(settings.sutherland),
      pressure_(std::move(pressure)),
      temperature_(std::move(temperature)),
      density_(std::move(density)),
      speed_of_sound_(std::move(speed_of_sound)) {}

AtmosphereState TableAtmosphere::evaluate(double altitude_m) const {
  const double pressure = pressure_.evaluate({altitude_m});
  const double temperature = temperature_.evaluate({altitude_m});
  const double density = density_ ? density_->evaluate({altitude_m})
                                  : gas_density_kg_m3(pressure, temperature, molecular_weight_kg_kmol_);  // Eq. IV-5
  const double sound = speed_of_sound_ ? speed_of_sound_->evaluate({altitude_m})
                                       : speed_of_sound_m_s(temperature, molecular_weight_kg_kmol_, gamma_);
  return {pressure, density, temperature, sound, sutherland_viscosity_Pa_s(temperature, sutherland_)};
}

void TableAtmosphere::add_clamp_counts(math::TableClampCounts& counts) const {
  for (const math::Table1D* table : {&pressure_, &temperature_, density_ ? &*density_ : nullptr,
                                     speed_of_sound_ ? &*speed_of_sound_ : nullptr})
    if (table) math::add_clamp_count(counts, table->name(), table->clamp_count());
}

}  // namespace openpost::atmosphere

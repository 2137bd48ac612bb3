#pragma once
// The atmosphere interface (manual Section IV, "Atmosphere Models"): the air's state at an
// altitude. Every model returns SI values; evaluation allocates nothing, is const and may run on
// several threads at once. Models are built from settings by make_atmosphere (factory.hpp).

namespace openpost::atmosphere {

struct AtmosphereState {
  double pressure_Pa = 0.0;
  double density_kg_m3 = 0.0;
  double temperature_K = 0.0;        // kinetic (1976) or molecular-scale (1962, POST's constant M)
  double speed_of_sound_m_s = 0.0;   // 0 in vacuum: see mach_number
  double dynamic_viscosity_Pa_s = 0.0;
};

class Atmosphere {
 public:
  Atmosphere() = default;
  Atmosphere(const Atmosphere&) = default;
  Atmosphere& operator=(const Atmosphere&) = default;
  Atmosphere(Atmosphere&&) = default;
  Atmosphere& operator=(Atmosphere&&) = default;
  virtual ~Atmosphere() = default;

  // The state at `altitude_m`: POST's oblate altitude h, geometric, above the planet surface.
  [[nodiscard]] virtual AtmosphereState evaluate(double altitude_m) const = 0;
};

// Mach number = airspeed / speed of sound, defined as 0 where there is no speed of sound (the
// vacuum model): no air means no compressibility, and Mach 0 keeps aerodynamic tables in range
// while the dynamic pressure, and so every aerodynamic force, is zero.
[[nodiscard]] inline double mach_number(double airspeed_m_s, double speed_of_sound_m_s) {
  return speed_of_sound_m_s > 0.0 ? airspeed_m_s / speed_of_sound_m_s : 0.0;
}

}  // namespace openpost::atmosphere

#pragma once
// The atmosphere interface (manual Section IV, "Atmosphere Models"): the air's state at an
// altitude. Every model returns SI values; evaluation allocates nothing, is const and may run on
// several threads at once. Models are built from settings by make_atmosphere (factory.hpp).

#include <cstdint>
#include <string_view>

#include "openpost/atmosphere/altitude_range.hpp"
#include "openpost/math/clamp_counter.hpp"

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
  // Outside altitude_range(), as outside() says (altitude_range.hpp).
  [[nodiscard]] virtual AtmosphereState evaluate(double altitude_m) const = 0;

  // Where the model is defined (every altitude unless it has a floor or a ceiling).
  [[nodiscard]] const AltitudeRange& altitude_range() const { return range_; }
  [[nodiscard]] AltitudeOutside outside() const { return outside_; }
  // The evaluations clamped to altitude_range() so far (under AltitudeOutside::clamp).
  [[nodiscard]] std::uint64_t clamp_count() const { return clamp_counter_.value(); }
  // Adds the model's clamped look-ups to `counts` for the end-of-run report: clamp_count() under
  // the model's name ("US1976"), and a tabulated model's tables' under their NAMEs.
  virtual void add_clamp_counts(math::TableClampCounts& counts) const {
    math::add_clamp_count(counts, name_, clamp_count());
  }

 protected:
  // A model defined in `range` only; `name` (static storage: the deck name, "US1976") is in the
  // out-of-range message.
  Atmosphere(std::string_view name, AltitudeRange range, AltitudeOutside outside)
      : name_(name), range_(range), outside_(outside) {}

  // The altitude to evaluate the model at: `altitude_m` inside the range (NaN stays NaN), the
  // nearest limit under clamp (counted); throws DiagnosticError under error.
  [[nodiscard]] double admitted_altitude_m(double altitude_m) const {
    if (altitude_m >= range_.floor_m && altitude_m <= range_.ceiling_m) [[likely]]
      return altitude_m;
    if (altitude_m != altitude_m) return altitude_m;  // NaN
    if (outside_ == AltitudeOutside::error) throw_out_of_range(altitude_m);
    clamp_counter_.increment();
    return altitude_m < range_.floor_m ? range_.floor_m : range_.ceiling_m;
  }

 private:
  [[noreturn]] void throw_out_of_range(double altitude_m) const;

  std::string_view name_ = "NONE";
  AltitudeRange range_;
  AltitudeOutside outside_ = AltitudeOutside::clamp;
  math::ClampCounter clamp_counter_;
};

// Mach number = airspeed / speed of sound, defined as 0 where there is no speed of sound (the
// vacuum model): no air means no compressibility, and Mach 0 keeps aerodynamic tables in range
// while the dynamic pressure, and so every aerodynamic force, is zero.
[[nodiscard]] inline double mach_number(double airspeed_m_s, double speed_of_sound_m_s) {
  return speed_of_sound_m_s > 0.0 ? airspeed_m_s / speed_of_sound_m_s : 0.0;
}

}  // namespace openpost::atmosphere

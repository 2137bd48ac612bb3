#pragma once
// Winds (manual Eq. IV-16 to IV-19): the wind velocity relative to the planet, in the geographic
// frame G (x North, y East, z down), from tables of one argument. The argument is whatever the
// tables name (ARGS; POST's default is the oblate altitude) and the caller supplies its value.
// No wind tables (CalmWindSettings) means the atmosphere rotates with the planet.

#include <optional>
#include <string>
#include <variant>

#include "openpost/core/diagnostic.hpp"
#include "openpost/core/linear_algebra.hpp"
#include "openpost/math/table.hpp"

namespace openpost::atmosphere {

// Azimuth bias Az_wB of Eq. IV-16. Meteorological data give the direction the wind blows FROM
// (POST's preloaded 180 deg); vector data the direction it blows TOWARD (0).
inline constexpr double kMeteorologicalAzimuthBias_rad = 3.14159265358979323846;
inline constexpr double kVectorAzimuthBias_rad = 0.0;

struct CalmWindSettings {};

// The G-frame components directly (u_w, v_w, w_w); an omitted table is a zero component.
struct WindComponentSettings {
  std::optional<math::TableSpec> north_m_s;
  std::optional<math::TableSpec> east_m_s;
  std::optional<math::TableSpec> down_m_s;  // w_w: positive DOWN (G-frame z); an updraft is negative
  double scale = 1.0;                       // WNDSCL: multiplies the wind vector (> 0)
};

// Speed V_w, azimuth Az_w (clockwise from North) and the down component w_w (Eq. IV-16).
struct WindSpeedAzimuthSettings {
  math::TableSpec speed_m_s;
  math::TableSpec azimuth_rad;  // interpolated as given: a table crossing North must unwrap it
  std::optional<math::TableSpec> down_m_s;
  double azimuth_bias_rad = kMeteorologicalAzimuthBias_rad;
  double scale = 1.0;  // WNDSCL: multiplies the wind vector (> 0)
};

using WindSettings = std::variant<CalmWindSettings, WindComponentSettings, WindSpeedAzimuthSettings>;

class Wind {
 public:
  Wind() = default;  // calm

  // The wind relative to the planet in G components (m/s) at the tables' argument value, times
  // the settings' scale.
  [[nodiscard]] Vec3 wind_G(double argument) const;

  [[nodiscard]] bool calm() const { return mode_ == Mode::calm; }
  // The tables' argument name (ARGS), empty if they name none (then: the oblate altitude).
  [[nodiscard]] const std::string& argument_name() const { return argument_name_; }
  // Adds its tables' clamped look-ups (deck OUTSIDE = 'CLAMP') to `counts`, by table NAME.
  void add_clamp_counts(math::TableClampCounts& counts) const;

 private:
  enum class Mode { calm, components, speed_azimuth };
  friend std::optional<Wind> make_wind(const WindSettings& settings, Diagnostics& out);

  Mode mode_ = Mode::calm;
  std::optional<math::Table1D> first_;   // north or speed
  std::optional<math::Table1D> second_;  // east or azimuth
  std::optional<math::Table1D> down_;
  double azimuth_bias_rad_ = 0.0;
  double scale_ = 1.0;
  std::string argument_name_;
};

// The wind model, or nothing with every problem appended to `out`: each table must be valid with
// one argument, all tables must name the same argument, the speed/azimuth form needs both, and the
// scale must be finite and > 0.
[[nodiscard]] std::optional<Wind> make_wind(const WindSettings& settings, Diagnostics& out);

// Throwing convenience: DiagnosticError with the first problem.
[[nodiscard]] Wind make_wind(const WindSettings& settings);

// Eq. IV-17: the wind in inertial components, wind_I = C_GI^T wind_G.
[[nodiscard]] inline Vec3 wind_I(const Vec3& wind_G, const Mat3& C_GI) { return C_GI.transpose() * wind_G; }

// Eq. IV-18: the atmosphere-relative velocity in inertial components,
// v_rel_I = v_I - omega_I x r_I - wind_I, with omega_I the planet's rotation vector.
[[nodiscard]] inline Vec3 air_relative_velocity_I(const Vec3& v_I, const Vec3& r_I, const Vec3& omega_I,
                                                  const Vec3& wind_I) {
  return v_I - omega_I.cross(r_I) - wind_I;
}

}  // namespace openpost::atmosphere
